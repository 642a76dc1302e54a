// T7: superposing twists of different bodies with a borrowed right operand (a + &b)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Base; body L1; body Tool; }
fn main() {
    let a = Twist::<Ee, Tool, L1, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, L1, Base, World>::assume_from_raw(MotionCoords::zero());
    let _ = a + &b;
}
