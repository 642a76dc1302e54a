// F5: unary minus as the reaction.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let w = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let _ = -w;
}
