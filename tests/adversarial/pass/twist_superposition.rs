// PASS: superposition of twists with identical tags, scaling (a motion subspace times a rate), and the inverse.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::x() });
    let b = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::y() });
    let s = MotionSubspace::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::y() });
    let sum = a + s * 0.5;
    let total: Twist<Ee, Tool, World, World> = [a, b].into_iter().reduce(|x, y| x + y).unwrap();
    let back: Twist<Ee, World, Tool, World> = sum.inverse();
    let _ = (total, back);
}
