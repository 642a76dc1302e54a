// I1: Inertia::newton_euler_at_rest on a body whose twist is not zero: the gyroscopic term is dropped.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Arm; }
fn main() {
    let i = Inertia::<Arm, Arm, Arm>::assume_from_raw(InertiaCoords::from_com(
        2.0, &Vector3::new(0.1, 0.0, 0.0), &Matrix3::identity()));
    let v = Twist::<Arm, Arm, World, Arm>::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 3.0), linear: Vector3::zeros() });
    let a = Acceleration::<Arm, Arm, World, Arm>::assume_from_raw(MotionCoords::zero());
    let _spinning = v;
    let f = i.newton_euler_at_rest(&a);
    let _ = f;
}
