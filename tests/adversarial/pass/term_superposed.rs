// PASS: the coupling term superposed onto a plain sum equals compose_moving.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 2.0), linear: Vector3::zeros() });
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords { angular: Vector3::zeros(), linear: Vector3::x() });
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a_wb = a_wd.compose_moving(&v_wd, &a_db, &v_db);
    // the plain chain is zero here: compose_moving is the coupling term alone (compared as coordinates:
    // a Term never adds to, or is subtracted from, a relation).
    let term = v_wd.cross_motion(&v_db);
    assert_eq!(a_wb.as_coords().linear - term.as_coords().linear, Vector3::zeros());
}
