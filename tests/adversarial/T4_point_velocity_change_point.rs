// T4: moves the linear part of a twist to another point on its own (forgets the omega x r term).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body B; }
fn main() {
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::x() });
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::y());
    let _ = v.linear().change_point(&p);
}
