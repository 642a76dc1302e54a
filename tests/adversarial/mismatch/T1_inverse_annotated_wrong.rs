// T1: annotates the inverse twist with the original body/reference order.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let back: Twist<Ee, Tool, World, World> = v.inverse();
    let _ = back;
}
