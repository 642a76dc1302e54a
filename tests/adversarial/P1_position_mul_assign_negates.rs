// P1: negating a position in place (p *= -1.0) instead of inverse()
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let mut p = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    p *= -1.0;
}
