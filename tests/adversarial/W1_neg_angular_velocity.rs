// W1: negates an angular velocity with unary minus.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Tool; }
fn main() {
    let w = AngularVelocity::<Tool, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 1.0));
    let back = -w;
    let _ = back;
}
