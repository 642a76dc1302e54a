// W1: w * -1.0 used as the angular velocity of World relative to Tool: keeps the tags Tool wrt World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Tool; }
fn main() {
    let w_world_tool = AngularVelocity::<Tool, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 1.0));
    let w_tool_world = w_world_tool * -1.0; // meant inverse()
    let _ = w_world_tool + w_tool_world;
}
