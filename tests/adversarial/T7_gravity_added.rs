// T7: adds two gravity fields (the Earth's and a 'correction'), as if fields superposed like pushes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; }
fn main() {
    let g = Gravity::<Base>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let tilt = Gravity::<Base>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let _ = g + tilt;
}
