// P6: change_ref_point with a helper that is not at the current reference point.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; point C; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_c_world = Position::<World, C, World>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p = p_a_b.change_ref_point(&p_c_world);
    let _ = p;
}
