// A2: -1.0 * a used as the acceleration of the world seen from the moving body, then added to it.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; }
fn main() {
    let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::z(), linear: Vector3::zeros() });
    let a_dw_guess = -1.0 * a_wd; // no observer change: still A(Disc wrt World)
    let _ = a_wd + a_dw_guess;
}
