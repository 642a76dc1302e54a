// T7/G2: Default::default() as a 'zero' twist of a moving body relative to the world.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v: Twist<Ee, Tool, World, World> = Default::default();
    let _ = v;
}
