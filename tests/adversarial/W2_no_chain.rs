// W2: composes angular velocities that do not chain.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Upper; body Lower; body Hand; }
fn main() {
    let w_wu = AngularVelocity::<Upper, World, World>::assume_from_raw(Vector3::z());
    let w_lh = AngularVelocity::<Hand, Lower, World>::assume_from_raw(Vector3::z());
    let w = w_wu.compose(&w_lh);
    let _ = w;
}
