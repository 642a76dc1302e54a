// I1: Newton-Euler relative to a moving body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; body Cart; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let v = Twist::<P, Link, Cart, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Link, Cart, World>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v, &a);
}
