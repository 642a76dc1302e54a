// T6: rebody_rigid with a proof about another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Gripper; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let proof: Rigid<Gripper, Gripper> = Rigid::same_body();
    let _ = v.rebody_rigid(&proof);
}
