// F5: Wrench::zero() - w as the reaction: the result still acts on Arm by Hand.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let w_hand_on_arm = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let on_hand = Wrench::zero() - w_hand_on_arm; // meant w.reaction()
    let total = w_hand_on_arm + on_hand;
    let _ = total;
}
