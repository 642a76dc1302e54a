// P1: reverses a position by scaling with -1.0 (keeps the tags B wrt A) instead of inverse().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_b_a = p_a_b * -1.0;
    let _ = p_b_a;
}
