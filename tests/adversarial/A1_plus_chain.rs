// A1: chains accelerations with `+`, dropping the coupling term v_ED x v_DC.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a_wb: Acceleration<P, Bead, World, World> = a_wd + a_db;
    let _ = a_wb;
}
