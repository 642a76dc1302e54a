// T1: v - v - v as negation: the reversed motion keeps the original tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let reversed = v - v - v;
    let _ = reversed;
}
