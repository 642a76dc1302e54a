// P7: the rotation is built inline with from_axis_angle and its tags are inferred from express_in,
// so any rotation (here the world-from-tool angle with the wrong sign/direction) is accepted.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; basis ToolAxes; }
fn main() {
    let p_in_world = Position::<B, A, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    // the user has R_world_tool (tool axes rotated +0.3 about z) but needs R_tool_world:
    let p_in_tool: Position<B, A, ToolAxes> =
        p_in_world.express_in(&Orientation::assume_from_axis_angle(&Vector3::z_axis(), 0.3));
    let _ = p_in_tool;
}
