// G3: implements the kind trait Point by hand with World's point tag.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Origin;
impl Marker for Origin { const NAME: &'static str = "origin"; }
impl Point for Origin {
    const ID: TagId = <World as Point>::ID;
    const TAG: PointId = <World as Point>::TAG;
}
fn main() {}
