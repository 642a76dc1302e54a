// A3: Plucker-transforms a classical acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Disc; }
fn main() {
    let a_c = Acceleration::<Disc, Disc, World, Disc, Classical>::assume_from_raw(MotionCoords::zero());
    let x = Pose::<Disc, World>::assume_from_raw(PoseCoords::identity());
    let _ = a_c.transform_by(&x);
}
