// T6: rnea::forward_step_at_rest given the base's moving acceleration (not an AtRest one), as if the
// at-rest step could start from any state.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::forward_step_at_rest;
use semdyn::dynamics::gravity_as_base_acceleration;
semdyn::tags! { link Base; link Arm; }
fn main() {
    let x_base_arm = Pose::<Arm, Base>::assume_from_raw(PoseCoords::identity());
    // SAFETY: the base is bolted to the floor.
    let fixed: Rigid<Base, World> = unsafe { Rigid::assume() };
    let a_base = gravity_as_base_acceleration(&Gravity::<Base>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81)), &fixed);
    let s = MotionSubspace::<Arm, Arm, Base, Arm>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let a_arm = forward_step_at_rest(&x_base_arm, &a_base, &s, 0.0, 0.0);
    let _ = a_arm;
}
