// T7: iter().sum() of borrowed twists (an empty sum is a zero twist of B wrt World)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let vs: Vec<Twist<P, B, World, World>> = Vec::new();
    let _: Twist<P, B, World, World> = vs.iter().sum();
}
