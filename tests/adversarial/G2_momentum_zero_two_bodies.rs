// G2: a zero momentum of a body relative to another, from nothing
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let _ = Momentum::<P, B, World, World>::zero();
}
