// T1: negates a joint subspace to get the parent relative to the child.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link L0; link L1; }
fn main() {
    let s = MotionSubspace::<L1, L1, L0, L1>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let _ = -s;
}
