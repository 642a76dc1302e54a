// T7: generic helper `fn add<T: Add<Output = T>>(a: T, b: T)` called with twists of different bodies.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::ops::Add;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn add<T: Add<Output = T>>(a: T, b: T) -> T { a + b }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = add(a, b);
}
