// Asserting that a body is inertial takes `unsafe`, in the typed and the checked world.
use semdyn::semantics::tags::decl::BodyDecl;
use semdyn::semantics::{Inertial, InertialFlag, Marker};
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Trolley;
impl Marker for Trolley {
    const NAME: &'static str = "trolley";
}
impl BodyDecl for Trolley {
    const INERTIAL: InertialFlag = InertialFlag::asserted();
}
impl Inertial for Trolley {}
fn main() {}
