// I1: at-rest proof from a zero joint twist relative to the parent, not the world
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Upper; link Lower; }
fn main() {
    let s = MotionSubspace::<Lower, Lower, Upper, Lower>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let a = Acceleration::<Lower, Lower, World, Lower>::assume_from_raw(MotionCoords::zero());
    let _ = AtRest::new(&a, &(s * 0.0));
}
