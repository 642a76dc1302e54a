// A1: an empty Sum gives a zero acceleration of any tags; zero + coupling term turns the Term into
// a whole acceleration A(Bead wrt World).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let zero: Acceleration<P, Bead, World, World> = std::iter::empty().sum();
    let a_wb = zero + v_wd.cross_motion(&v_db);
    let i = Inertia::<Bead, P, World>::assume_from_raw(InertiaCoords::zero());
    let _ = i.newton_euler(&v_wd.compose(&v_db), &a_wb);
}
