// I2: starts an accumulation of inertias from a zero inertia, typed as any body's.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let _ = Inertia::<B, P, World>::zero();
}
