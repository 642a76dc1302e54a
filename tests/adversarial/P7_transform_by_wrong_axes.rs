// P7: Position::transform_by with a pose whose frame's axes are not the position's basis.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Tip; basis CamAxes; link Tool; }
fn main() {
    // tip relative to the tool origin but in camera axes
    let p = Position::<Tip, Tool, CamAxes>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let x_world_tool = Pose::<Tool, World>::assume_from_raw(PoseCoords::identity());
    let q = p.transform_by(&x_world_tool);
    let _ = q;
}
