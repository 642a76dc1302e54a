// A1: compose_moving given the joint's unit motion subspace S as v_DC instead of S * qd:
// same type, so the coupling term is off by the factor qd.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let (qd, qdd) = (3.0, 0.5);
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 2.0), linear: Vector3::zeros() });
    let s = MotionSubspace::<P, Bead, Disc, World>::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(), linear: Vector3::x() });
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(s.as_coords().scale(qdd));
    let a_wb = a_wd.compose_moving(&v_wd, &a_db, &s); // meant &(s * qd)
    let _ = (a_wb, qd);
}
