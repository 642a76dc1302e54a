// A3: to_classical with the twist of another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let a = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = a.to_classical(&v_wd);
}
