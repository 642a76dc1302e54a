// F1: adds a body's contribution directly onto a resultant (by Net) without into_net().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let mut children = NetWrench::<P, Arm, World>::zero();
    let from_hand = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    children += from_hand;
}
