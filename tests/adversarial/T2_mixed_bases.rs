// T2: composes twists expressed in different bases.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Link1; body Tool; basis Link1Axes; }
fn main() {
    let v_world_link1 = Twist::<Ee, Link1, World, World>::assume_from_raw(MotionCoords::zero());
    let v_link1_tool = Twist::<Ee, Tool, Link1, Link1Axes>::assume_from_raw(MotionCoords::zero());
    let v = v_world_link1.compose(&v_link1_tool);
    let _ = v;
}
