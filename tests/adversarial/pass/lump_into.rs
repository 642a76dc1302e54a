// PASS: a rigidly attached tool lumped into the flange about one point, then summed.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Tool; body Flange; }
fn main() {
    // SAFETY: the tool is bolted to the flange.
    let tool_on_flange: Rigid<Tool, Flange> = unsafe { Rigid::assume() };
    let i_tool = Inertia::<Tool, P, World>::assume_from_raw(InertiaCoords::from_com(0.5, &Vector3::zeros(), &(Matrix3::identity() * 0.01)));
    let i_flange = Inertia::<Flange, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &(Matrix3::identity() * 0.01)));
    let total = i_flange + i_tool.lump_into(&tool_on_flange);
    assert!((total.mass() - 1.5).abs() < 1e-12);
}
