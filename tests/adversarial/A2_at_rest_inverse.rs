// A2: inverse() of an at-rest acceleration (the acceleration of the world relative to the body)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let r = AtRest::new(&a, &v).unwrap();
    let _ = r.inverse();
}
