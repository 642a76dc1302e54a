// F4: power of a wrench on another body
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; body C; body E; }
fn main() {
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let f = Wrench::<P, C, E, World>::assume_from_raw(ForceCoords::zero());
    let _ = v.power(&f);
}
