// X2: annotates a pose inverse with the original frames.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; }
fn main() {
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords::identity());
    let x: Pose<Base, World> = x_world_base.inverse();
    let _ = x;
}
