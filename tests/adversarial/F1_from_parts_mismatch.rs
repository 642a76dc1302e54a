// F1: Wrench::from_parts with the force of another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let w_arm = Wrench::<P, Arm, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let w_hand = Wrench::<P, Hand, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let _ = Wrench::from_parts(&w_arm.moment(), &w_hand.force());
}
