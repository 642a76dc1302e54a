// I1/T7: scaling an at-rest acceleration (-1.0 * a)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let r = AtRest::new(&a, &v).unwrap();
    let _ = -1.0 * r;
}
