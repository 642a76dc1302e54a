// T6: Rigid::same_body() for two different bodies (a rigidity proof from nothing)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body Flange; body Tool; }
fn main() {
    let _ = Rigid::<Tool, Flange>::same_body();
}
