// F1: scaling a contribution in place (w *= 0.5) to split it between two contacts
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point C; body Foot; body Ground; }
fn main() {
    let mut w = Wrench::<C, Foot, Ground, World>::assume_from_raw(ForceCoords::zero());
    w *= 0.5;
}
