// W2: composes angular velocities expressed in different bases.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Upper; body Lower; basis UpperAxes; }
fn main() {
    let w_wu = AngularVelocity::<Upper, World, World>::assume_from_raw(Vector3::z());
    let w_ul = AngularVelocity::<Lower, Upper, UpperAxes>::assume_from_raw(Vector3::z());
    let w = w_wu.compose(&w_ul);
    let _ = w;
}
