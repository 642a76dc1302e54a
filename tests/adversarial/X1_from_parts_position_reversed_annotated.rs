// X1: Pose::from_parts (frames from the let annotation) with the position of the reference origin relative to the frame origin.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let r_base_tool = Orientation::<Tool, Base>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let p_tool_base = Position::<Base, Tool, Base>::assume_from_raw(Vector3::new(-0.2, 0.0, 0.0));
    let x_base_tool: Pose<Tool, Base> = Pose::from_parts(&r_base_tool, &p_tool_base);
    let _ = x_base_tool;
}
