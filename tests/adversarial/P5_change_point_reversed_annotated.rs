// P5: reversed change_point helper, with the intended result annotated (let x: Position<B, World, World>).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let p_world_a = Position::<A, World, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_b_a = Position::<A, B, World>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p_world_b: Position<B, World, World> = p_world_a.change_point(&p_b_a);
    let _ = p_world_b;
}
