// G2: a zero point velocity of one body relative to another, from nothing
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let _ = PointVelocity::<P, Arm, World, World>::zero();
}
