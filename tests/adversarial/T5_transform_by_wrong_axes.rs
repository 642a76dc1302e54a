// T5: transform_by with a pose whose axes are not the twist's basis (twist in world axes).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Hand; }
fn main() {
    let v = Twist::<Hand, Hand, World, World>::assume_from_raw(MotionCoords::zero());
    let x_world_hand = Pose::<Hand, World>::assume_from_raw(PoseCoords::identity());
    let v_w = v.transform_by(&x_world_hand);
    let _ = v_w;
}
