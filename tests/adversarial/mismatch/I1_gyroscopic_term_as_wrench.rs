// I1: binds the gyroscopic Term to a variable typed as the net wrench.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let v = Twist::<P, Link, World, World>::assume_from_raw(MotionCoords::zero());
    let f: NetWrench<P, Link, World> = v.cross_force(&i.momentum(&v));
    let _ = f;
}
