// P2: composes two positions that do not chain (p_world_elbow then p_wrist_ee skips elbow->wrist).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Elbow; point Wrist; point Ee; }
fn main() {
    let p_world_elbow = Position::<Elbow, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.3));
    let p_wrist_ee = Position::<Ee, Wrist, World>::assume_from_raw(Vector3::new(0.1, 0.0, 0.0));
    let p_world_ee = p_world_elbow.compose(&p_wrist_ee);
    let _ = p_world_ee;
}
