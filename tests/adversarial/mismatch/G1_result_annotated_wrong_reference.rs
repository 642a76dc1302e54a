// G1: writes the result's tags by hand (Tool relative to Link1) for a composition that is Tool relative to World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Link1; body Tool; }
fn main() {
    let v_world_link1 = Twist::<Ee, Link1, World, World>::assume_from_raw(MotionCoords::zero());
    let v_link1_tool = Twist::<Ee, Tool, Link1, World>::assume_from_raw(MotionCoords::zero());
    let v: Twist<Ee, Tool, Link1, World> = v_world_link1.compose(&v_link1_tool);
    let _ = v;
}
