// F1: rnea::backward_step with the net wrench and the children's wrench swapped (both Wrench<C, C, Net, C>).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::backward_step;
semdyn::tags! { link Base; link Arm; }
fn main() {
    let x_base_arm = Pose::<Arm, Base>::assume_from_raw(PoseCoords::identity());
    let s = MotionSubspace::<Arm, Arm, Base, Arm>::assume_from_raw(MotionCoords {
        angular: Vector3::z(), linear: Vector3::zeros() });
    let net = NetWrench::<Arm, Arm, Arm>::assume_from_raw(ForceCoords {
        moment: Vector3::new(0.0, 0.0, 1.0), force: Vector3::zeros() });
    let children = PartialWrench::<Arm, Arm, Arm>::assume_from_raw(ForceCoords {
        moment: Vector3::new(0.0, 0.0, 0.2), force: Vector3::zeros() });
    let (tau, _on_base) = backward_step(&children, &net, &s, &x_base_arm);
    let _ = tau;
}
