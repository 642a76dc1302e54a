// P1: annotates the inverse with the original tags (believes inverse() keeps Of/Wrt).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_back: Position<B, A, World> = p_a_b.inverse();
    let _ = p_back;
}
