// T7: + on two checked twists of different bodies
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::checked::{DynTwist, Names};
fn main() {
    let mut n = Names::new();
    let (ee, tool, l1, base) = (n.point("ee").unwrap(), n.body("tool").unwrap(), n.body("l1").unwrap(), n.body("base").unwrap());
    let w = n.world_basis();
    let a = DynTwist::assume_from_raw(MotionTags { at: ee, of: tool, wrt: l1, basis: w }, MotionCoords::zero());
    let b = DynTwist::assume_from_raw(MotionTags { at: ee, of: l1, wrt: base, basis: w }, MotionCoords::zero());
    let _ = a + b;
}
