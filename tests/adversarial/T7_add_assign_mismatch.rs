// T7: `+=` accumulates a twist of another body into a twist.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let mut acc = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let other = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    acc += other;
}
