// PASS: the wrenches of two sources on one body, gathered as partial sums, summed by reference.
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point C; body Foot; body Ground; body Hand; }
fn main() {
    let a = Wrench::<C, Foot, Ground, World>::assume_from_raw(ForceCoords::zero());
    let b = Wrench::<C, Foot, Hand, World>::assume_from_raw(ForceCoords::zero());
    let ws = [a.into_partial(), b.into_partial()];
    let _: PartialWrench<C, Foot, World> = ws.iter().sum();
}
