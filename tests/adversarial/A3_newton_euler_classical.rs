// A3: Newton-Euler with a classical acceleration.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Bead; }
fn main() {
    let i = Inertia::<Bead, P, World>::assume_from_raw(InertiaCoords::zero());
    let v = Twist::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Bead, World, World, Classical>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v, &a);
}
