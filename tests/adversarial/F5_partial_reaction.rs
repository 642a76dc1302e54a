// F5: reaction() of a partial sum (no single body exerts it)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let w = PartialWrench::<P, B, World>::zero();
    let _ = w.reaction();
}
