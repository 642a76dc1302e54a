// T1: negates a borrowed twist by scaling it, `&v * -1.0`, to reverse it.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::Vector3;
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let back = &v * -1.0;
}
