// T2: composes twists at different reference points (the README's example).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; point Ee; body Link1; body Tool; }
fn main() {
    let v_world_link1 = Twist::<Wrist, Link1, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let v_link1_tool = Twist::<Ee, Tool, Link1, World>::assume_from_raw(MotionCoords::zero());
    let v = v_world_link1.compose(&v_link1_tool);
    let _ = v;
}
