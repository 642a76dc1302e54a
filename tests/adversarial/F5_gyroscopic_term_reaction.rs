// F5/I1: reaction() of the gyroscopic term of a resultant
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body B; }
fn main() {
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<B, P, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::zeros(), &Matrix3::identity()));
    let t = v.cross_force(&i.momentum(&v));
    let _ = t.reaction();
}
