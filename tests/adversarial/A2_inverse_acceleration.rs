// A2: reverses an acceleration (observer swap) as if it were a twist: needs the twists, no inverse().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; }
fn main() {
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let a_dw = a_wd.inverse();
    let _ = a_dw;
}
