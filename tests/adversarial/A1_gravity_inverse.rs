// A1: g.inverse() to make the base acceleration -g by hand
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
fn main() {
    let g = Gravity::<World>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let _ = g.inverse();
}
