// F4: pairs a twist and a wrench at different points.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body Arm; }
fn main() {
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let w = Wrench::<Q, Arm, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let _ = v.power(&w);
}
