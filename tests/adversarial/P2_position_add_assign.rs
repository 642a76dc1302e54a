// P2: accumulates positions with +=, as if they added like vectors.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point A; point B; }
fn main() {
    let mut p = Position::<B, A, World>::assume_from_raw(Vector3::x());
    let q = Position::<B, A, World>::assume_from_raw(Vector3::y());
    p += q;
}
