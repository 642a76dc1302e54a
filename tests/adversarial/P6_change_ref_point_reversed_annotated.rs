// P6: reversed change_ref_point helper (Position<New, Old> instead of Position<Old, New>), result annotated.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_a_world = Position::<World, A, World>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p_world_b: Position<B, World, World> = p_a_b.change_ref_point(&p_a_world);
    let _ = p_world_b;
}
