// T1: *= -1.0 on a checked twist
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::checked::{DynTwist, Names};
fn main() {
    let mut n = Names::new();
    let (ee, tool) = (n.point("ee").unwrap(), n.body("tool").unwrap());
    let mut a = DynTwist::assume_from_raw(MotionTags { at: ee, of: tool, wrt: n.world_body(), basis: n.world_basis() }, MotionCoords::zero());
    a *= -1.0;
}
