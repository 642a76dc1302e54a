// T7: generic helper `fn add<A: Add<B>, B>(a: A, b: B) -> A::Output` with twists of different reference bodies.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::ops::Add;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn add<A: Add<B>, B>(a: A, b: B) -> A::Output { a + b }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Tool, Arm, World>::assume_from_raw(MotionCoords::zero());
    let _ = add(a, b);
}
