// PASS: transform_by_inverse given the inverse pose is the same as transform_by (types agree).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Hand; }
fn main() {
    let v = Twist::<Hand, Hand, World, Hand>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let x_world_hand = Pose::<Hand, World>::assume_from_raw(PoseCoords { rotation: Rotation3::identity(), translation: Vector3::x() });
    let a: Twist<World, Hand, World, World> = v.transform_by_inverse(&x_world_hand.inverse());
    let b: Twist<World, Hand, World, World> = v.transform_by(&x_world_hand);
    assert!((a.as_coords().linear - b.as_coords().linear).norm() < 1e-12);
}
