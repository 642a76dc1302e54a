// A1: passes the coupling Term where the whole acceleration is needed (Newton-Euler).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; }
fn main() {
    let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Bead, P, World>::assume_from_raw(InertiaCoords::zero());
    let _ = i.newton_euler(&v_wd.compose(&v_db), &v_wd.cross_motion(&v_db));
}
