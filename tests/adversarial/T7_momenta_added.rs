// T7: adds the momenta of a body computed twice (once per inertia part), instead of adding the inertias.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; }
fn main() {
    let i = Inertia::<Arm, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::x(), &(Matrix3::identity() * 0.01)));
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let h = i.momentum(&v);
    let _ = h + h;
}
