// PASS: one RNEA joint: forward_step, Newton-Euler, backward_step (no children).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::gravity_as_base_acceleration;
use semdyn::dynamics::rnea::{backward_step, forward_step};
semdyn::tags! { link L0; link L1; }
fn main() {
    let x_01 = Pose::<L1, L0>::assume_from_raw(PoseCoords { rotation: Rotation3::identity(), translation: Vector3::new(0.0, 0.0, 0.3) });
    let v0 = Twist::<L0, L0, World, L0>::assume_from_raw(MotionCoords::zero());
    // SAFETY: L0 is the fixed base, bolted to the floor.
    let fixed: Rigid<L0, World> = unsafe { Rigid::assume() };
    let g = Gravity::<L0>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let a0 = gravity_as_base_acceleration(&g, &fixed);
    let s1 = MotionSubspace::<L1, L1, L0, L1>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let (v1, a1) = forward_step(&x_01, &v0, &a0, &s1, 0.5, 0.1);
    let i1 = Inertia::<L1, L1, L1>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.2, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let f1 = i1.newton_euler(&v1, &a1);
    let (tau, on_base) = backward_step(&f1, &PartialWrench::<L1, L1, L1>::zero(), &s1, &x_01);
    let _: Wrench<L0, L0, L1, L0> = on_base;
    assert!(tau.is_finite());
}
