// P6: change_ref_point helper expressed in another basis.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; basis ToolAxes; }
fn main() {
    let p_a_b = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let p_world_a = Position::<A, World, ToolAxes>::assume_from_raw(Vector3::new(0.0, 1.0, 0.0));
    let p = p_a_b.change_ref_point(&p_world_a);
    let _ = p;
}
