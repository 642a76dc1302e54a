// T1: zero (an empty Sum) minus v: negation without inverse(), tags kept.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let zero: Twist<Ee, Tool, World, World> = Vec::new().into_iter().sum();
    let reversed = zero - v;
    let _ = reversed;
}
