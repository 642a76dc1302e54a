// PASS: checked twin superposition with identical tags, and a mismatch returning Err.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() }).erase();
    let s = a.try_add(&a).unwrap();
    assert_eq!(s.as_coords().angular.z, 2.0);
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    assert!(a.try_add(&b).is_err());
}
