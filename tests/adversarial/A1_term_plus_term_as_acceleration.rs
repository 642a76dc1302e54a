// A1: term + term passed as an acceleration to to_classical.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let t = v_wd.cross_motion(&v_db) + v_wd.cross_motion(&v_db);
    let _ = t.to_classical(&v_wd.compose(&v_db));
}
