// F3: wrench transform_by with a pose whose origin is not the wrench's point.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; link Link; }
fn main() {
    let w = Wrench::<Com, Link, World, Link>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let x_world_link = Pose::<Link, World>::assume_from_raw(PoseCoords::identity());
    let _ = w.transform_by(&x_world_link);
}
