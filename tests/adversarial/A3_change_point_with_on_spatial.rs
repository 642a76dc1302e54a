// A3: change_point_with (the classical shift) applied to a spatial acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Bead; }
fn main() {
    let a = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let w = AngularVelocity::<Bead, World, World>::assume_from_raw(Vector3::z());
    let _ = a.change_point_with(&p, &w);
}
