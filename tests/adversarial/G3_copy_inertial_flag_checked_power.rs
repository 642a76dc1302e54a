// G3/F4: hand-written body declaration copying World's INERTIAL flag: the checked power() accepts it.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::tags::decl;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Ship;
impl Marker for Ship { const NAME: &'static str = "ship"; }
impl decl::BodyDecl for Ship { type Motion = <World as decl::BodyDecl>::Motion; }
semdyn::tags! { point P; body Crane; }
fn main() {
    let v = Twist::<P, Crane, Ship, World>::assume_from_raw(MotionCoords::zero()).erase();
    let w = Wrench::<P, Crane, World, World>::assume_from_raw(ForceCoords::zero()).erase();
    let p = v.power(&w).unwrap();
    let _ = p;
}
