// T7: adds twists taken at different points.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; point Ee; body Tool; }
fn main() {
    let a = Twist::<Wrist, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = a + b;
}
