// G1: re-labels a pose by binding it to a variable of another pose type.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let x_world_tool: Pose<Tool, World> = x_world_base;
    let _ = x_world_tool;
}
