// X1: Pose::from_parts with no annotation at all on the frames (inferred later from a compose).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let r_tool_base = Orientation::<Base, Tool>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let p_base_tool = Position::<Tool, Base, Base>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let x = Pose::from_parts(&r_tool_base, &p_base_tool);
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let x_world_tool: Pose<Tool, World> = x_world_base.compose(&x);
    let _ = x_world_tool;
}
