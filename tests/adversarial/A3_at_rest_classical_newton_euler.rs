// A3: Newton-Euler at rest with a classical acceleration
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let a = Acceleration::<P, B, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let r = AtRest::new(&a, &v).unwrap();
    let _ = i.newton_euler_at_rest(&r);
}
