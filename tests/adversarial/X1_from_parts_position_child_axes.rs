// X1: Pose::from_parts with the position expressed in the child's axes instead of the reference axes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let r_base_tool = Orientation::<Tool, Base>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let p_base_tool_in_tool = Position::<Tool, Base, Tool>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let x = Pose::<Tool, Base>::from_parts(&r_base_tool, &p_base_tool_in_tool);
    let _ = x;
}
