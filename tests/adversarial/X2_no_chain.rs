// X2: composes poses that do not chain (X_world_base . X_flange_tool).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Flange; link Tool; }
fn main() {
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let x_flange_tool = Pose::<Tool, Flange>::assume_from_raw(PoseCoords::identity());
    let x = x_world_base.compose(&x_flange_tool);
    let _ = x;
}
