// P3: as P3_mixed_bases, with the result annotated as if both were in world axes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Elbow; point Wrist; basis ToolAxes; }
fn main() {
    let p_world_elbow = Position::<Elbow, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.3));
    let p_elbow_wrist = Position::<Wrist, Elbow, ToolAxes>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let p_world_wrist: Position<Wrist, World, World> = p_world_elbow.compose(&p_elbow_wrist);
    let _ = p_world_wrist;
}
