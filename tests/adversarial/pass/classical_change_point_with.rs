// PASS: a classical acceleration shifted with its angular velocity (change_point_with).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Disc; }
fn main() {
    let v = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let a = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero()).to_classical(&v);
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::x());
    let a_q: Acceleration<Q, Disc, World, World, Classical> = a.change_point_with(&p, &v.angular());
    assert!((a_q.as_coords().linear + Vector3::x()).norm() < 1e-12);
}
