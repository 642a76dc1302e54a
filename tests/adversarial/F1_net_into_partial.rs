// F1: the resultant passed off as a partial sum (net.into_partial())
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let net = i.newton_euler(&v, &a);
    let _ = net.into_partial();
}
