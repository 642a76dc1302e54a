// A1: compose_moving with a second acceleration that is not relative to the first's body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; body Other; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_ob = Acceleration::<P, Bead, Other, World>::assume_from_raw(MotionCoords::zero());
    let _ = a_wd.compose_moving(&v_wd, &a_ob, &v_db);
}
