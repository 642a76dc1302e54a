// PASS: Newton-Euler for a body relative to World, with the gyroscopic term superposed by hand as a check.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(2.0, &Vector3::new(0.1, 0.0, 0.0), &Matrix3::identity()));
    let v = Twist::<P, Link, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let a = Acceleration::<P, Link, World, World>::assume_from_raw(MotionCoords { angular: Vector3::x(), linear: Vector3::zeros() });
    let f = i.newton_euler(&v, &a);
    // I·a (the same acceleration of the body at rest) and the gyroscopic term v ×* I·v, compared
    // with the resultant outside the types (a Term never adds to a relation).
    let still = Twist::<P, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let i_a = i.newton_euler_at_rest(&AtRest::new(&a, &still).unwrap());
    let gyro = v.cross_force(&i.momentum(&v));
    let by_parts = i_a.as_coords().moment + gyro.as_coords().moment;
    assert!((f.as_coords().moment - by_parts).norm() < 1e-12);
}
