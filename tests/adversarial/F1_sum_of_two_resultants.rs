// F1: adds two Newton-Euler resultants (of two poses of one body) as if they superposed.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let i = Inertia::<Arm, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let f1 = i.newton_euler(&v, &a);
    let a2 = Acceleration::<P, Arm, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(), linear: Vector3::new(0.0, 0.0, 2.0) });
    let f2 = i.newton_euler(&v, &a2);
    let _ = f1 + f2;
}
