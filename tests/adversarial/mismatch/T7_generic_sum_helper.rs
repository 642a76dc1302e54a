// T7: a generic `total<T: Sum>` over an array mixing twists of two bodies.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::iter::Sum;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn total<T: Sum + Copy>(xs: &[T]) -> T { xs.iter().copied().sum() }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = total(&[a, b]);
}
