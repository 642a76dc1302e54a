// P4: poses multiplied child-first (X_base_tool * X_world_base).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let x_base_tool = Pose::<Tool, Base>::assume_from_raw(PoseCoords::identity());
    let x_world_tool: Pose<Tool, World> = x_base_tool * x_world_base;
    let _ = x_world_tool;
}
