// G2: a zero angular velocity of one body relative to another, from nothing
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Arm; }
fn main() {
    let _ = AngularVelocity::<Arm, World, World>::zero();
}
