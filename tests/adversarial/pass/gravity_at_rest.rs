// PASS: gravity torque of one link at rest: base acceleration -g, at-rest step, newton_euler_at_rest.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::{backward_step, forward_step_at_rest, gravity_as_base_acceleration_at_rest};
semdyn::tags! { link L0; link L1; }
fn main() {
    let x_01 = Pose::<L1, L0>::assume_from_raw(PoseCoords::identity());
    // SAFETY: L0 is the fixed base, bolted to the floor.
    let fixed: Rigid<L0, World> = unsafe { Rigid::assume() };
    let g = Gravity::<L0>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let a0 = gravity_as_base_acceleration_at_rest(&g, &fixed);
    let s1 = MotionSubspace::<L1, L1, L0, L1>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let a1 = forward_step_at_rest(&x_01, &a0, &s1, 0.0, 0.0).expect("the joint is at rest");
    assert!(forward_step_at_rest(&x_01, &a0, &s1, 0.5, 0.0).is_none());
    let i1 = Inertia::<L1, L1, L1>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.5, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let f1 = i1.newton_euler_at_rest(&a1);
    let (tau, _) = backward_step(&f1, &PartialWrench::<L1, L1, L1>::zero(), &s1, &x_01);
    assert!((tau.abs() - 0.5 * 9.81).abs() < 1e-9);
}
