// F4: RNEA backward step with the parent's joint subspace
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::backward_step;
semdyn::tags! { link L0; link L1; link L2; }
fn main() {
    let x_12 = Pose::<L2, L1>::assume_from_raw(PoseCoords::identity());
    let f2 = Wrench::<L2, L2, Net, L2>::assume_from_raw(ForceCoords::zero());
    let s1 = MotionSubspace::<L1, L1, L0, L1>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let _ = backward_step(&f2, &PartialWrench::<L2, L2, L2>::zero(), &s1, &x_12);
}
