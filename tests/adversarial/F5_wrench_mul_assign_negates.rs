// F5: negating a wrench in place (w *= -1.0) instead of reaction()
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point C; body Link; body Earth; }
fn main() {
    let mut w = Wrench::<C, Link, Earth, World>::assume_from_raw(ForceCoords::zero());
    w *= -1.0;
}
