// G3: declares a body inertial by implementing Inertial without `unsafe`.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Ground; body Link; }
impl Inertial for Ground {}
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::zero());
    let v = Twist::<P, Link, Ground, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Link, Ground, World>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v, &a);
}
