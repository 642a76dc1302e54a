// P2: a generic `add<T: Add<Output = T>>` helper used to chain two positions with different tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::ops::Add;
semdyn::tags! { point Elbow; point Wrist; }
fn add<T: Add<Output = T>>(a: T, b: T) -> T { a + b }
fn main() {
    let p_world_elbow = Position::<Elbow, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.3));
    let p_elbow_wrist = Position::<Wrist, Elbow, World>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let p = add(p_world_elbow, p_elbow_wrist);
    let _ = p;
}
