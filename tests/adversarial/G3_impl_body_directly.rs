// G3: implements the kind trait Body by hand, copying World's tag.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Boat;
impl Marker for Boat { const NAME: &'static str = "boat"; }
impl Body for Boat {
    const INERTIAL: bool = true;
    const ID: TagId = <World as Body>::ID;
    const TAG: BodyId = <World as Body>::TAG;
}
fn main() {}
