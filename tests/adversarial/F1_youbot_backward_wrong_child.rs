// F1: youBot chain: joint 3's backward step given link 5's reaction as the children's wrench.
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
    let x_23: Pose<ArmLink3, ArmLink2> = x(0.15);
    let f3 = NetWrench::<ArmLink3, ArmLink3, ArmLink3>::assume_from_raw(ForceCoords::zero());
    let r5 = Wrench::<ArmLink4, ArmLink4, ArmLink5, ArmLink4>::assume_from_raw(ForceCoords::zero());
    let _ = backward_step(&f3, &r5.into_partial(), &revolute::<ArmLink3, ArmLink2>(), &x_23);
}
