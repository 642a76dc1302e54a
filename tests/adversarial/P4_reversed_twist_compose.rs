// P4: twists composed child-first (V_DC.compose(V_ED)).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Upper; body Lower; }
fn main() {
    let v_world_upper = Twist::<Ee, Upper, World, World>::assume_from_raw(MotionCoords::zero());
    let v_upper_lower = Twist::<Ee, Lower, Upper, World>::assume_from_raw(MotionCoords::zero());
    let v = v_upper_lower.compose(&v_world_upper);
    let _ = v;
}
