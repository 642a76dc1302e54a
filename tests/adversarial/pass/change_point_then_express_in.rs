// PASS: NOTATION.md section 5: change_point, then express_in with the inverse rotation.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; point Ee; body Hand; basis HandAxes; }
fn main() {
    let v = Twist::<Wrist, Hand, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 2.0), linear: Vector3::zeros() });
    let p_wrist_ee = Position::<Ee, Wrist, World>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let r_world_hand = Orientation::<HandAxes, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.3);
    let v_ee_in_hand: Twist<Ee, Hand, World, HandAxes> =
        v.change_point(&p_wrist_ee).express_in(&r_world_hand.inverse());
    assert!((v_ee_in_hand.as_coords().linear.norm() - 0.2).abs() < 1e-12);
}
