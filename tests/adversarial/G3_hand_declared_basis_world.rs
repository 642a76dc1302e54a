// G3: hand-written declaration (impl Marker + decl::BasisDecl, no macro) of a camera basis named "world".
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::tags::decl;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct CamAxes;
impl Marker for CamAxes { const NAME: &'static str = "world"; }
impl decl::BasisDecl for CamAxes {}
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v = Twist::<Ee, Tool, World, CamAxes>::assume_from_raw(MotionCoords::zero());
    let v_w: Twist<Ee, Tool, World, World> = v.erase().try_typed().unwrap();
    let _ = v_w;
}
