// G3: hand-written body declaration named "world" that copies World's INERTIAL flag (no unsafe written):
// its runtime tag IS World's, so erase()/try_typed() turns a twist relative to a moving cart into one relative to World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::tags::decl;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Cart;
impl Marker for Cart { const NAME: &'static str = "world"; }
impl decl::BodyDecl for Cart { type Motion = <World as decl::BodyDecl>::Motion; }
semdyn::tags! { point Ee; body Tool; }
fn main() {
    let v_cart_tool = Twist::<Ee, Tool, Cart, World>::assume_from_raw(MotionCoords::zero());
    let v_world_tool: Twist<Ee, Tool, World, World> = v_cart_tool.erase().try_typed().unwrap();
    let a = Acceleration::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Tool, Ee, World>::assume_from_raw(InertiaCoords::zero());
    let _ = i.newton_euler(&v_world_tool, &a);
}
