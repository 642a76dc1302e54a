// T6: chains two rigid proofs that do not share a body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body A; body B; body C; body D; }
fn main() {
    let ab: Rigid<A, A> = Rigid::same_body();
    let cd: Rigid<C, C> = Rigid::same_body();
    let _ = ab.then(cd);
}
