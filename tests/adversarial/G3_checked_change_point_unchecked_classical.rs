// G3/A3: checked twin change_point_unchecked on a classical acceleration: the spatial shift, silently.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Disc; }
fn main() {
    let a = Acceleration::<P, Disc, World, World, Classical>::assume_from_raw(MotionCoords::zero()).erase();
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::x()).erase();
    let shifted = a.change_point_unchecked(&p);
    let _ = shifted;
}
