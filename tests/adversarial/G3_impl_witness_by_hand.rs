// G3: implements the T2Point witness by hand so that twists at different points compose.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::rules::T2Point;
semdyn::tags! { point Wrist; point Ee; body Link1; body Tool; }
impl T2Point<Wrist> for Ee {}
fn main() {
    let v_world_link1 = Twist::<Wrist, Link1, World, World>::assume_from_raw(MotionCoords::zero());
    let v_link1_tool = Twist::<Ee, Tool, Link1, World>::assume_from_raw(MotionCoords::zero());
    let _ = v_world_link1.compose(&v_link1_tool);
}
