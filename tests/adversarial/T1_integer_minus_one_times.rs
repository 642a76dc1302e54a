// T1: -1 * v with an integer literal (negation in disguise)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = -1 * v;
}
