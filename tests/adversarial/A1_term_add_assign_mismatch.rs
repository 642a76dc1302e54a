// T7: accumulating a term of another motion into a term (t1 += t2)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; body Other; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let v_do = Twist::<P, Other, Disc, World>::assume_from_raw(MotionCoords::zero());
    let mut t1 = v_wd.cross_motion(&v_db);
    let t2 = v_wd.cross_motion(&v_do);
    t1 += t2;
}
