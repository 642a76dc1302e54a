// PASS: a generic Add helper with two twists of identical tags, and PartialEq between them.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::ops::Add;
semdyn::tags! { point Ee; body Tool; }
fn add<T: Add<Output = T>>(a: T, b: T) -> T { a + b }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let s = add(a, a);
    assert!(s == a + a);
}
