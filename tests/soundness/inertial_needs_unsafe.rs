// Asserting that a body is inertial takes `unsafe`: a declaration written by hand
// needs the `unsafe impl` of `Declared`, and `Inertial` follows only from a body so
// declared (copying World's flag, or implementing `Inertial`, is refused).
use semdyn::semantics::tags::decl::{BodyDecl, InertialReference};
use semdyn::semantics::{Inertial, Marker};
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Trolley;
impl Marker for Trolley {
    const NAME: &'static str = "trolley";
}
impl BodyDecl for Trolley {
    type Motion = InertialReference;
}
semdyn::tags! { body Cart; }
impl Inertial for Cart {}
fn main() {}
