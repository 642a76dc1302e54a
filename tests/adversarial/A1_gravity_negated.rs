// A1: negates gravity by hand to get the base acceleration (the -g trick), with the base's fixity unproven.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; }
fn main() {
    let g = Gravity::<Base>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let a0 = -g;
    let _ = a0;
}
