// F3: wrench transform_by with a pose whose axes are not the wrench's basis.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Link; }
fn main() {
    let w = Wrench::<Link, Link, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let x_world_link = Pose::<Link, World>::assume_from_raw(PoseCoords::identity());
    let _ = w.transform_by(&x_world_link);
}
