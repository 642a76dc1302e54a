// T5: RNEA forward step with the parent's twist in world axes instead of its own
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::forward_step;
semdyn::tags! { link L0; link L1; }
fn main() {
    let x_01 = Pose::<L1, L0>::assume_from_raw(PoseCoords::identity());
    let v0 = Twist::<L0, L0, World, World>::assume_from_raw(MotionCoords::zero());
    let a0 = Acceleration::<L0, L0, World, L0>::assume_from_raw(MotionCoords::zero());
    let s1 = MotionSubspace::<L1, L1, L0, L1>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let _ = forward_step(&x_01, &v0, &a0, &s1, 0.5, 0.1);
}
