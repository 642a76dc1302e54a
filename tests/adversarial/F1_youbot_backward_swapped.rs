// F1: youBot chain: link 4's backward step with its resultant and the child reaction swapped.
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
    let x_34: Pose<ArmLink4, ArmLink3> = x(0.13);
    let f4 = NetWrench::<ArmLink4, ArmLink4, ArmLink4>::assume_from_raw(ForceCoords::zero());
    let r5 = Wrench::<ArmLink4, ArmLink4, ArmLink5, ArmLink4>::assume_from_raw(ForceCoords::zero());
    let (t4, _r4) = backward_step(&r5.into_partial(), &f4, &revolute::<ArmLink4, ArmLink3>(), &x_34);
    let _ = t4;
}
