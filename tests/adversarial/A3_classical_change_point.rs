// A3: shifts a classical acceleration with the spatial change_point (missing omega x (omega x r)).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Disc; }
fn main() {
    let a_c = Acceleration::<P, Disc, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let _ = a_c.change_point(&p);
}
