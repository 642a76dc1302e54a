// T8: gyroscopic term with the momentum of another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let v_arm = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let v_hand = Twist::<P, Hand, World, World>::assume_from_raw(MotionCoords::zero());
    let i_hand = Inertia::<Hand, P, World>::assume_from_raw(InertiaCoords::zero());
    let h_hand = i_hand.momentum(&v_hand);
    let _ = v_arm.cross_force(&h_hand);
}
