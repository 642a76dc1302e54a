// O1: Orientation::<B, B>::from_axis_angle builds a non-identity rotation of a basis relative to itself
// (its own inverse would differ from it).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Hand; }
fn main() {
    let r_hand_hand = Orientation::<Hand, Hand>::from_axis_angle(&Vector3::z_axis(), 0.7);
    let twice = r_hand_hand * r_hand_hand; // still Orientation<Hand, Hand>, now 1.4 rad
    assert!(twice.angle() > 1.0);
}
