// P5: change_point with the reversed helper (position of the old point relative to the new one).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_world_a = Position::<A, World, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_b_a = Position::<A, B, World>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p_world_b = p_world_a.change_point(&p_b_a);
    let _ = p_world_b;
}
