// W2: chains angular velocities with `+` (superposition) instead of compose().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Upper; body Lower; }
fn main() {
    let w_wu = AngularVelocity::<Upper, World, World>::assume_from_raw(Vector3::z());
    let w_ul = AngularVelocity::<Lower, Upper, World>::assume_from_raw(Vector3::z());
    let w = w_wu + w_ul;
    let _ = w;
}
