// PASS: Pose::from_parts with the frames taken from a let annotation, parts in the right direction.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let r_base_tool = Orientation::<Tool, Base>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let p_base_tool = Position::<Tool, Base, Base>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let x_base_tool: Pose<Tool, Base> = Pose::from_parts(&r_base_tool, &p_base_tool);
    assert_eq!(x_base_tool.position(), p_base_tool);
}
