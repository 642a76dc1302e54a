// G3: hand-written point declaration reusing another marker's runtime name ("tcp").
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::tags::decl;
semdyn::tags! { point Tcp = "tcp"; body Tool; }
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Flange;
impl Marker for Flange { const NAME: &'static str = "tcp"; }
impl decl::PointDecl for Flange {}
fn main() {
    let v = Twist::<Tcp, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let v_flange: Twist<Flange, Tool, World, World> = v.erase().try_typed().unwrap();
    let _ = v_flange;
}
