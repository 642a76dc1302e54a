// I1: Newton-Euler with the body's zero twist relative to itself
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let _ = i.newton_euler(&Twist::<P, B, B, World>::zero(), &a);
}
