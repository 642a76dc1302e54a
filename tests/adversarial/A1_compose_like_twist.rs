// A1: composes accelerations like twists (there is no plain compose: the coupling term is missing).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a_wb = a_wd.compose(&a_db);
    let _ = a_wb;
}
