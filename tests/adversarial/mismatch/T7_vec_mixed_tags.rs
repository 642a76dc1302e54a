// T7: collects twists of two bodies in one Vec and sums them.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let total: Twist<Ee, Tool, World, World> = vec![a, b].into_iter().sum();
    let _ = total;
}
