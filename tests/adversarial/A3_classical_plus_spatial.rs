// A3: adds a classical and a spatial acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; }
fn main() {
    let a_s = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_c = Acceleration::<P, Disc, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let _ = a_s + a_c;
}
