// I1: Newton-Euler with the motion at another point than the inertia's.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; }
fn main() {
    let i = Inertia::<Link, Com, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let v = Twist::<Joint, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<Joint, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v, &a);
}
