// P1: reverses a position with unary minus instead of inverse(); -p_ab would still claim
// to be the position of B relative to A.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_b_a = -p_a_b;
    let _ = p_b_a;
}
