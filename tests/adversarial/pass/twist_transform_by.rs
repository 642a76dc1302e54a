// PASS: Plucker transform of a body twist with its pose (KDL Frame*Twist).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Hand; body Ball; }
fn main() {
    let v_in_hand = Twist::<Hand, Ball, World, Hand>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let x_world_hand = Pose::<Hand, World>::assume_from_raw(PoseCoords {
        rotation: Rotation3::identity(), translation: Vector3::new(1.0, 0.0, 0.0) });
    let v_world: Twist<World, Ball, World, World> = v_in_hand.transform_by(&x_world_hand);
    let v_back: Twist<Hand, Ball, World, Hand> = v_world.transform_by(&x_world_hand.inverse());
    assert!((v_back.as_coords().linear - v_in_hand.as_coords().linear).norm() < 1e-12);
}
