// G1: `as` cast between relation types with different tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let w = v as Twist<Ee, Arm, World, World>;
    let _ = w;
}
