// T1: flipping a joint's motion subspace in place (s *= -1.0)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Upper; link Lower; }
fn main() {
    let mut s = MotionSubspace::<Lower, Lower, Upper, Lower>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    s *= -1.0;
}
