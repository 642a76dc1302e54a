// T6: gravity_as_base_acceleration for a moving link with the trivial proof Rigid::same_body()
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::gravity_as_base_acceleration;
semdyn::tags! { link L1; }
fn main() {
    let g = Gravity::<L1>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    let _ = gravity_as_base_acceleration(&g, &Rigid::<L1, L1>::same_body());
}
