// G3: hand-written body declaration copying World's INERTIAL flag (no unsafe): the checked twin's
// Newton-Euler accepts motion relative to that moving carousel.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::semantics::tags::decl;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Carousel;
impl Marker for Carousel { const NAME: &'static str = "carousel"; }
impl decl::BodyDecl for Carousel { type Motion = <World as decl::BodyDecl>::Motion; }
semdyn::tags! { point P; body Rider; }
fn main() {
    let i = Inertia::<Rider, P, World>::assume_from_raw(InertiaCoords::zero()).erase();
    let v = Twist::<P, Rider, Carousel, World>::assume_from_raw(MotionCoords::zero()).erase();
    let a = Acceleration::<P, Rider, Carousel, World>::assume_from_raw(MotionCoords::zero()).erase();
    let f = i.newton_euler(&v, &a).unwrap();
    let _ = f;
}
