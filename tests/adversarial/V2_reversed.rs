// V2: point velocities composed in the reversed order.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Upper; body Lower; }
fn main() {
    let v_wu = Twist::<Ee, Upper, World, World>::assume_from_raw(MotionCoords::zero()).linear();
    let v_ul = Twist::<Ee, Lower, Upper, World>::assume_from_raw(MotionCoords::zero()).linear();
    let v = v_ul.compose(&v_wu);
    let _ = v;
}
