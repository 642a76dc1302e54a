// A3: converts an already spatial acceleration with to_spatial.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Bead; }
fn main() {
    let a = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let v = Twist::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = a.to_spatial(&v);
}
