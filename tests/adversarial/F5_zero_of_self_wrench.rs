// F5: starts a sum of the wrenches 'exerted by Arm on Arm' from zero(), an internal force typed as a push.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let internal = Wrench::<P, Arm, Arm, World>::zero();
    let _ = internal;
}
