// F5: a wrench 'exerted by Arm on Arm' has a reaction of the same type: w + w.reaction() cancels.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let w = Wrench::<P, Arm, Arm, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let cancelled = w + w.reaction();
    let _ = cancelled;
}
