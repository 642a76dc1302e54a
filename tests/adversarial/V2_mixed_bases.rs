// V2: composes point velocities expressed in different bases.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Upper; body Lower; basis UpperAxes; }
fn main() {
    let v_wu = Twist::<Ee, Upper, World, World>::assume_from_raw(MotionCoords::zero()).linear();
    let v_ul = Twist::<Ee, Lower, Upper, UpperAxes>::assume_from_raw(MotionCoords::zero()).linear();
    let v = v_wu.compose(&v_ul);
    let _ = v;
}
