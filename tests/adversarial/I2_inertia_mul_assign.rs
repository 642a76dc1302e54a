// I2: scaling an inertia in place (i *= 2.0): an inertia is of a body, it has no multiple
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; body Link; }
fn main() {
    let mut i = Inertia::<Link, Com, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    i *= 2.0;
}
