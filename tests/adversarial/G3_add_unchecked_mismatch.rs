// G3/T7: checked twin add_unchecked on twists of different bodies: no error, wrong tags kept.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let a = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let b = Twist::<Ee, Arm, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let s = a.add_unchecked(&b);
    let _ = s;
}
