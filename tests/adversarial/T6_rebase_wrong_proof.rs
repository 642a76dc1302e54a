// T6: rebase_rigid with a proof that does not start at the twist's reference body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Flange; body Table; body Camera; }
fn main() {
    let v = Twist::<Ee, Tool, Table, World>::assume_from_raw(MotionCoords::zero());
    let proof: Rigid<Flange, Flange> = Rigid::same_body(); // the tool's table is not the flange
    let _ = v.rebase_rigid(&proof);
}
