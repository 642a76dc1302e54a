// X1: Pose::from_parts with frames inferred from a let annotation and the orientation reversed.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let r_tool_base = Orientation::<Base, Tool>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let p_base_tool = Position::<Tool, Base, Base>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let x_base_tool: Pose<Tool, Base> = Pose::from_parts(&r_tool_base, &p_base_tool);
    let _ = x_base_tool;
}
