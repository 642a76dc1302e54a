// I1: adds the gyroscopic term onto newton_euler's result, which already contains it.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let v = Twist::<P, Link, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let a = Acceleration::<P, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let f = i.newton_euler(&v, &a) + v.cross_force(&i.momentum(&v));
    let _ = f;
}
