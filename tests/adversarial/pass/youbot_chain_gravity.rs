// PASS: the youBot arm typed link by link: gravity torques of the store model.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
fn main() {
    let arm = semdyn::youbot::chain::ArmChain::new(&semdyn::youbot::reference::store_model().unwrap()).unwrap();
    let g = arm.gravity(&[0.0, 30f64.to_radians(), 0.0, 0.0, 0.0]).unwrap();
    assert!((g[1] + 4.5478).abs() < 5e-5);
}
