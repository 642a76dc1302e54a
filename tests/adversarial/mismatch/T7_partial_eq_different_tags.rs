// T7: compares (==) twists of different bodies, as if they were the same quantity.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    assert!(a == b);
}
