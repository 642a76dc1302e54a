// T6: rebase_rigid with a same-body proof, result annotated with a different reference body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Table; body Floor; }
fn main() {
    let v = Twist::<Ee, Tool, Table, World>::assume_from_raw(MotionCoords::zero());
    let v_floor: Twist<Ee, Tool, Floor, World> = v.rebase_rigid(&Rigid::same_body());
    let _ = v_floor;
}
