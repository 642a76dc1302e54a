// T8: motion cross product of twists at different points.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<Q, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let _ = v_wd.cross_motion(&v_db);
}
