// X2: youBot chain: a forward step from link 1 straight to link 3 (X_13 = X_12 X_23) with joint 3's subspace.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::{backward_step, forward_step, forward_step_at_rest};
use semdyn::dynamics::gravity_as_base_acceleration;
use semdyn::youbot::chain::{ArmChain, ArmLink0, ArmLink1, ArmLink2, ArmLink3, ArmLink4, ArmLink5};

fn x<C: Frame, P: Frame>(z: f64) -> Pose<C, P> {
    Pose::assume_from_raw(PoseCoords { rotation: Rotation3::identity(), translation: Vector3::new(0.0, 0.0, z) })
}
fn revolute<C: Point + Body + Basis, P: Body>() -> MotionSubspace<C, C, P, C> {
    MotionSubspace::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() })
}
fn main() {
    let x_12: Pose<ArmLink2, ArmLink1> = x(0.1);
    let x_23: Pose<ArmLink3, ArmLink2> = x(0.15);
    let x_13 = x_12.compose(&x_23);
    let v1 = Twist::<ArmLink1, ArmLink1, World, ArmLink1>::assume_from_raw(MotionCoords::zero());
    let a1 = Acceleration::<ArmLink1, ArmLink1, World, ArmLink1>::assume_from_raw(MotionCoords::zero());
    let s3 = revolute::<ArmLink3, ArmLink2>();
    let _ = forward_step(&x_13, &v1, &a1, &s3, 0.4, 0.0);
}
