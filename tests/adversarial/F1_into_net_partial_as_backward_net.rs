// F1: a partial sum (gravity.into_net()) passed to backward_step as the link's Newton-Euler resultant.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::backward_step;
semdyn::tags! { link Base; link Arm; }
fn main() {
    let x_base_arm = Pose::<Arm, Base>::assume_from_raw(PoseCoords::identity());
    let s = MotionSubspace::<Arm, Arm, Base, Arm>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let gravity = Wrench::<Arm, Arm, World, Arm>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: -9.81 * Vector3::z() });
    let (tau, _) = backward_step(&gravity.into_partial(), &PartialWrench::<Arm, Arm, Arm>::zero(), &s, &x_base_arm);
    let _ = tau;
}
