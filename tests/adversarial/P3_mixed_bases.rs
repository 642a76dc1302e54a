// P3: composes a position in world axes with one in the tool axes without express_in().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Elbow; point Wrist; basis ToolAxes; }
fn main() {
    let p_world_elbow = Position::<Elbow, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.3));
    let p_elbow_wrist = Position::<Wrist, Elbow, ToolAxes>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let p_world_wrist = p_world_elbow.compose(&p_elbow_wrist);
    let _ = p_world_wrist;
}
