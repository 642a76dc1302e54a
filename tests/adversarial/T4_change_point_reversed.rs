// T4: change_point with the reversed helper (position of the old point relative to the new one).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; point Ee; body Hand; }
fn main() {
    let v = Twist::<Wrist, Hand, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let p_ee_wrist = Position::<Wrist, Ee, World>::assume_from_raw(Vector3::new(-0.1, 0.0, 0.0));
    let v_ee = v.change_point(&p_ee_wrist);
    let _ = v_ee;
}
