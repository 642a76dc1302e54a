// T2: composes twists whose bodies do not chain (missing link).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Link1; body Link2; body Tool; }
fn main() {
    let v_world_link1 = Twist::<Ee, Link1, World, World>::assume_from_raw(MotionCoords::zero());
    let v_link2_tool = Twist::<Ee, Tool, Link2, World>::assume_from_raw(MotionCoords::zero());
    let v = v_world_link1.compose(&v_link2_tool);
    let _ = v;
}
