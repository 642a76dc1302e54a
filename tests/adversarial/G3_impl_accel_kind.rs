// G3: implements AccelKind by hand to make a third acceleration kind that passes as spatial.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Mine;
impl Marker for Mine { const NAME: &'static str = "mine"; }
impl AccelKind for Mine { const KIND: AccelKindId = AccelKindId::Spatial; }
fn main() {}
