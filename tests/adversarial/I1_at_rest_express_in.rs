// I1: re-expresses an at-rest acceleration, keeping the at-rest proof for a value it was not made from.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; basis Tool; }
fn main() {
    let a = Acceleration::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let r = AtRest::new(&a, &v).unwrap();
    let o = Orientation::<World, Tool>::assume_from_axis_angle(&Vector3::z_axis(), 0.1);
    let _ = r.express_in(&o);
}
