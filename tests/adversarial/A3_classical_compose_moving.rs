// A3: compose_moving on a classical acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a_wd = Acceleration::<P, Disc, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let _ = a_wd.compose_moving(&v_wd, &a_db, &v_db);
}
