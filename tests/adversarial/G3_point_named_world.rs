// G3: a point marker named "world" is the world origin at runtime: a position relative to the base
// origin re-typed as relative to the world origin.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point BaseOrigin = "world"; point Ee; }
fn main() {
    let p = Position::<Ee, BaseOrigin, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.5));
    let p_world: Position<Ee, World, World> = p.erase().try_typed().unwrap();
    let _ = p_world;
}
