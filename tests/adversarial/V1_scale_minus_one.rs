// V1: 'reverses' a point velocity with -1.0 * v: the result still claims Tool relative to World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v_world_tool = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(), linear: Vector3::new(1.0, 0.0, 0.0) }).linear();
    let v_tool_world = -1.0 * v_world_tool; // meant: v_world_tool.inverse()
    let total = v_world_tool + v_tool_world;
    let _ = total;
}
