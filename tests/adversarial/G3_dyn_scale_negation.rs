// G3/T1: checked twin: dyn_twist * -1.0 reverses the motion keeping the tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let reversed = v * -1.0;
    let _ = reversed;
}
