// A1: binds the coupling Term to a variable typed as the acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let a: Acceleration<P, Bead, World, World> = v_wd.cross_motion(&v_db);
    let _ = a;
}
