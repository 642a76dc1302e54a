// A3: to_classical with the unit joint axis twist (S) instead of the actual twist (same type).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Bead; }
fn main() {
    let qd = 4.0;
    let s = MotionSubspace::<P, Bead, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::z(), linear: Vector3::x() });
    let a = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = (a.to_classical(&s), qd); // meant &(s * qd)
}
