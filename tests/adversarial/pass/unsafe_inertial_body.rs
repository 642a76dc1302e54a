// PASS: a body declared `unsafe inertial body` used for Newton-Euler and power.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; unsafe inertial body Ground; body Link; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let v = Twist::<P, Link, Ground, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Link, Ground, World>::assume_from_raw(MotionCoords::zero());
    let f = i.newton_euler(&v, &a);
    let _ = v.power(&f);
}
