// W1: an empty Sum gives a zero angular velocity of any tags; zero - w negates w without inverse().
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Tool; }
fn main() {
    let w = AngularVelocity::<Tool, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 1.0));
    let zero: AngularVelocity<Tool, World, World> = std::iter::empty().sum();
    let reversed = zero - w;
    let _ = reversed;
}
