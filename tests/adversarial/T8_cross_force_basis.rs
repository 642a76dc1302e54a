// T8: gyroscopic term with a momentum expressed in another basis.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; basis ArmAxes; }
fn main() {
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let v_local = Twist::<P, Arm, World, ArmAxes>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Arm, P, ArmAxes>::assume_from_raw(InertiaCoords::zero());
    let _ = v.cross_force(&i.momentum(&v_local));
}
