// G2/I1: AtRest::default() (an at-rest proof from nothing)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let _ = AtRest::<Acceleration<P, B, World, World>>::default();
}
