// T7: scaling a twist in place (v /= 2.0): a multiple of a twist keeps its tags but is no longer that twist
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let mut v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    v /= 2.0;
}
