// P5: change_point helper expressed in another basis than the position.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; basis ToolAxes; }
fn main() {
    let p_world_a = Position::<A, World, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_a_b = Position::<B, A, ToolAxes>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p_world_b = p_world_a.change_point(&p_a_b);
    let _ = p_world_b;
}
