// T1: scaling a twist in place by -1 (a negation in disguise: -V(B wrt W) is V(W wrt B))
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let mut v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    v *= -1.0;
}
