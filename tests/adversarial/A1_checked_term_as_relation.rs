// A1: checked twin: a zero DynAcceleration (x - x) plus try_add_term promotes the coupling Term to a
// whole acceleration, which then crosses into the typed world by try_typed.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let term = v_wd.cross_motion(&v_db).erase();
    let some = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let whole = some.sub_unchecked(&some).try_add_term(&term).unwrap();
    let a_wb: Acceleration<P, Bead, World, World> = whole.try_typed().unwrap();
    let _ = a_wb;
}
