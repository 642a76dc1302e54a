// F5: unary minus on a borrowed wrench (-&w) instead of reaction()
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point C; body Link; body Earth; }
fn main() {
    let w = Wrench::<C, Link, Earth, World>::assume_from_raw(ForceCoords::zero());
    let _ = -&w;
}
