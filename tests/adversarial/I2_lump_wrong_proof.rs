// I2: lump_into with a proof that is not about the inertia's body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Tool; body Flange; }
fn main() {
    let i = Inertia::<Tool, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let proof: Rigid<Flange, Flange> = Rigid::same_body();
    let _ = i.lump_into(&proof);
}
