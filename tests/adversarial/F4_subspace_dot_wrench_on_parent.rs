// F4: joint torque S.dot(f) with a wrench on the parent link
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Upper; link Lower; }
fn main() {
    let s = MotionSubspace::<Lower, Lower, Upper, Lower>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let f = Wrench::<Lower, Upper, Lower, Lower>::assume_from_raw(ForceCoords::zero());
    let _ = s.dot(&f);
}
