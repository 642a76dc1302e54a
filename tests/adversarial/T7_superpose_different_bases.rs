// T7: adds twists expressed in different bases.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; basis ToolAxes; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let b = Twist::<Ee, Tool, World, ToolAxes>::assume_from_raw(MotionCoords::zero());
    let _ = a - b;
}
