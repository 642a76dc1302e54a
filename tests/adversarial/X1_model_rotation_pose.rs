// X1: semdyn::model::rotation::pose builds a Pose of any two frames from raw numbers; here the
// numbers of X_tool_base are labelled X_base_tool (Pose<Tool, Base>) with no check.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::model::rotation;
semdyn::tags! { link Base; link Tool; }
fn main() {
    // the tool sits 0.2 m along x of the base; the user writes the inverse translation
    let x_base_tool: Pose<Tool, Base> = rotation::pose(Vector3::new(-0.2, 0.0, 0.0), rotation::rot_z(-0.5));
    let p = Position::<Tool, Tool, Tool>::zero().transform_by(&x_base_tool);
    let _ = p;
}
