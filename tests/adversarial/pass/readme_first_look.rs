// PASS: the README example: change_point to the end effector, then compose.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist = "wrist"; point Ee = "ee"; body Link1 = "link1"; body Tool = "tool"; }
fn main() {
    let v_world_link1 = Twist::<Wrist, Link1, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::zeros() });
    let v_link1_tool = Twist::<Ee, Tool, Link1, World>::assume_from_raw(MotionCoords::zero());
    let p_wrist_ee = Position::<Ee, Wrist, World>::assume_from_raw(Vector3::new(0.3, 0.0, 0.0));
    let v_world_tool: Twist<Ee, Tool, World, World> =
        v_world_link1.change_point(&p_wrist_ee).compose(&v_link1_tool);
    assert_eq!(v_world_tool.as_coords().linear, Vector3::new(0.0, 0.3, 0.0));
}
