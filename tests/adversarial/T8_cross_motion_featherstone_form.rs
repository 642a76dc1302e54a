// T8: Featherstone's v_i x v_J written literally (V_EC x V_DC) instead of the chain form V_ED x V_DC.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let v_wb = v_wd.compose(&v_db);
    let _ = v_wb.cross_motion(&v_db);
}
