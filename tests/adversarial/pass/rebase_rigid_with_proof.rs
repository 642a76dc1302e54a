// PASS: rebase_rigid with an (unsafe-asserted) rigid-attachment proof.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Table; body Floor; }
fn main() {
    // SAFETY: the table is bolted to the floor in this set-up.
    let table_on_floor: Rigid<Table, Floor> = unsafe { Rigid::assume() };
    let v = Twist::<Ee, Tool, Table, World>::assume_from_raw(MotionCoords::zero());
    let v_floor: Twist<Ee, Tool, Floor, World> = v.rebase_rigid(&table_on_floor);
    let same: Rigid<Tool, Tool> = Rigid::same_body();
    let _ = (v_floor.rebody_rigid(&same), table_on_floor.flip().then(Rigid::<Table, Table>::same_body()));
}
