// T1: -1.0 * v as the reverse twist: still typed Tool relative to World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v_world_tool = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let v_tool_world = -1.0 * v_world_tool; // meant v_world_tool.inverse()
    let _ = v_tool_world;
}
