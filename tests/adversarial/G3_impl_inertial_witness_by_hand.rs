// G3: implements the I1Inertial property witness by hand for a moving body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::rules::I1Inertial;
semdyn::tags! { body Cart; }
impl I1Inertial for Cart {}
fn main() {}
