// I1: kinetic energy with the twist in another basis than the inertia
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; basis BAxes; }
fn main() {
    let v = Twist::<P, B, World, BAxes>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let _ = i.kinetic_energy(&v);
}
