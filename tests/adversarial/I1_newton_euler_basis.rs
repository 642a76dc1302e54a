// I1: Newton-Euler with the motion in world axes and the inertia in link axes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Link; }
fn main() {
    let i = Inertia::<Link, Link, Link>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let v = Twist::<Link, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<Link, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v, &a);
}
