// G3/T2: checked twin compose_unchecked of twists that do not chain: no error.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Link1; body Link2; body Tool; }
fn main() {
    let a = Twist::<Ee, Link1, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let b = Twist::<Ee, Tool, Link2, World>::assume_from_raw(MotionCoords::zero()).erase();
    let v = a.compose_unchecked(&b);
    let _ = v;
}
