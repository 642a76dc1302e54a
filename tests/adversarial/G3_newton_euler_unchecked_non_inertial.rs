// G3/I1: checked twin newton_euler_unchecked with motion relative to a moving cart: no error.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; body Cart; }
fn main() {
    let i = Inertia::<Link, P, World>::assume_from_raw(InertiaCoords::zero()).erase();
    let v = Twist::<P, Link, Cart, World>::assume_from_raw(MotionCoords::zero()).erase();
    let a = Acceleration::<P, Link, Cart, World>::assume_from_raw(MotionCoords::zero()).erase();
    let _ = i.newton_euler_unchecked(&v, &a);
}
