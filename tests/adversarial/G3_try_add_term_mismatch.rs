// G3/A1: checked twin try_add_term with a coupling term of another body (runtime Err T7).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let term = v_wd.cross_motion(&v_db).erase();
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let _ = a_wd.try_add_term(&term).unwrap();
}
