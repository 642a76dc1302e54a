// P1: unary minus on a borrowed position (-&p)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let _ = -&p;
}
