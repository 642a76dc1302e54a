// I2: scales an inertia by -1.0 (negative mass) to 'remove' a part, keeping the body's tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let removed = i * -1.0;
    assert!(removed.mass() < 0.0);
}
