// I2: inertia transform_by with a pose whose origin is not the inertia's point.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; link Link; }
fn main() {
    let i = Inertia::<Link, Com, Link>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let x = Pose::<Link, World>::assume_from_raw(PoseCoords::identity());
    let _ = i.transform_by(&x);
}
