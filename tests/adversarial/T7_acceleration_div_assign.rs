// T7: scaling an acceleration in place (a /= 2.0)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let mut a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    a /= 2.0;
}
