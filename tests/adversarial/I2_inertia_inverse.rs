// I2: inverts an inertia as if it were a relation between two things.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::x(), &(Matrix3::identity() * 0.01)));
    let _ = i.inverse();
}
