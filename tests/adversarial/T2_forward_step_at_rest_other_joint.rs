// T2: claims the shoulder at rest with the elbow's subspace (the elbow's rates are the ones
// that are zero), so the at-rest step of the shoulder would go unchecked.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::{forward_step_at_rest, gravity_as_base_acceleration_at_rest};
semdyn::tags! { link Base; link Upper; link Lower; }
fn main() {
    // SAFETY: the base is bolted to the floor.
    let fixed: Rigid<Base, World> = unsafe { Rigid::assume() };
    let a_base = gravity_as_base_acceleration_at_rest(&Gravity::<Base>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81)), &fixed);
    let x_base_upper = Pose::<Upper, Base>::assume_from_raw(PoseCoords::identity());
    let s_elbow = MotionSubspace::<Lower, Lower, Upper, Lower>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let a_upper = forward_step_at_rest(&x_base_upper, &a_base, &s_elbow, 0.0, 0.0);
    let _ = a_upper;
}
