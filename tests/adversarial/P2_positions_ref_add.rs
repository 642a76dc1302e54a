// P2: adding borrowed positions (&p_ab + &p_bc) instead of compose
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; point C; }
fn main() {
    let p_ab = Position::<B, A, World>::assume_from_raw(Vector3::zeros());
    let p_bc = Position::<C, B, World>::assume_from_raw(Vector3::zeros());
    let _ = &p_ab + &p_bc;
}
