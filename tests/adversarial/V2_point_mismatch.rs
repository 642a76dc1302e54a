// V2: composes point velocities of different points.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; point Wrist; body Upper; body Lower; }
fn main() {
    let v_wu = Twist::<Wrist, Upper, World, World>::assume_from_raw(MotionCoords::zero()).linear();
    let v_ul = Twist::<Ee, Lower, Upper, World>::assume_from_raw(MotionCoords::zero()).linear();
    let v = v_wu.compose(&v_ul);
    let _ = v;
}
