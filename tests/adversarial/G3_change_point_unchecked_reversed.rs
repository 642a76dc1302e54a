// G3/T4: checked twin change_point_unchecked with the reversed helper: the 'new' point becomes the old one.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; point Ee; body Hand; }
fn main() {
    let v = Twist::<Wrist, Hand, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let p_ee_wrist = Position::<Wrist, Ee, World>::assume_from_raw(Vector3::x()).erase();
    let v2 = v.change_point_unchecked(&p_ee_wrist);
    let _ = v2;
}
