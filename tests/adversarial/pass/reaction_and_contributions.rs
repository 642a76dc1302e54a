// PASS: action and reaction; contributions summed as a partial sum with into_partial() (the resultant comes only from Newton-Euler).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let by_hand = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::x() });
    let gravity = Wrench::<P, Arm, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: -Vector3::z() });
    let on_hand: Wrench<P, Hand, Arm, World> = by_hand.reaction();
    let resultant: PartialWrench<P, Arm, World> = by_hand.into_partial() + gravity.into_partial();
    let _ = (on_hand, resultant);
}
