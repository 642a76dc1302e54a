// T8: gyroscopic term pairing a twist relative to World with a momentum relative to the base.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Base; }
fn main() {
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let v_rel = Twist::<P, Arm, Base, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Arm, P, World>::assume_from_raw(InertiaCoords::zero());
    let _ = v.cross_force(&i.momentum(&v_rel));
}
