// A3: change_point_with given the angular velocity of another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Disc; body Bead; }
fn main() {
    let a_c = Acceleration::<P, Bead, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let w_disc = AngularVelocity::<Disc, World, World>::assume_from_raw(Vector3::z());
    let _ = a_c.change_point_with(&p, &w_disc);
}
