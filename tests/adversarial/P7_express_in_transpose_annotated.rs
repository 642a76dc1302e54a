// P7: express_in with the transpose, result annotated as in the README (let p: Position<B, A, World> = ...).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; basis ToolAxes; }
fn main() {
    let p_in_tool = Position::<B, A, ToolAxes>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let r_tool_world = Orientation::<World, ToolAxes>::assume_from_axis_angle(&Vector3::z_axis(), 0.3);
    let p_in_world: Position<B, A, World> = p_in_tool.express_in(&r_tool_world);
    let _ = p_in_world;
}
