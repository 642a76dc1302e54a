// T2: youBot chain: link 2's twist handed to joint 4's forward step (whose parent is link 3).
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
    let x_34: Pose<ArmLink4, ArmLink3> = x(0.15);
    let v2 = Twist::<ArmLink2, ArmLink2, World, ArmLink2>::assume_from_raw(MotionCoords::zero());
    let a3 = Acceleration::<ArmLink3, ArmLink3, World, ArmLink3>::assume_from_raw(MotionCoords::zero());
    let s4 = revolute::<ArmLink4, ArmLink3>();
    let _ = forward_step(&x_34, &v2, &a3, &s4, 0.0, 0.0);
}
