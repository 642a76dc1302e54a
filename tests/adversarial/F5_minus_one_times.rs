// F5: -1.0 * w as the reaction (tags kept: still on Arm by Hand).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let w = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let reaction = -1.0 * w;
    let _ = w + reaction;
}
