// F2: moves a moment to another point on its own (forgets the r x f term).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; point Q; body B; body Env; }
fn main() {
    let w = Wrench::<P, B, Env, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::z() });
    let p = Position::<Q, P, World>::assume_from_raw(Vector3::x());
    let _ = w.moment().change_point(&p);
}
