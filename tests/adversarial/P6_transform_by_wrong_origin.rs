// P6: Position::transform_by with the pose of a frame whose origin is not the position's reference point.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Tip; link Base; link Tool; }
fn main() {
    // the tip relative to the tool origin, in tool axes
    let p_tool_tip = Position::<Tip, Tool, Tool>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let p = p_tool_tip.transform_by(&x_world_base);
    let _ = p;
}
