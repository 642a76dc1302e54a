// F1: an empty Sum typed as a resultant NetWrench: the resultant of no contributions, not from Newton-Euler.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let contributions: Vec<NetWrench<P, Arm, World>> = Vec::new();
    let resultant: NetWrench<P, Arm, World> = contributions.into_iter().sum();
    let _ = resultant;
}
