// I1: NetWrench::zero() asserted as the resultant on a moving body (equilibrium assumed, no Newton-Euler).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; }
fn main() {
    let resultant = NetWrench::<P, Link, World>::zero();
    let v = Twist::<P, Link, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let _ = v.power(&resultant);
}
