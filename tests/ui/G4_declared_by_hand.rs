// The kind traits come only from a declaration: a hand-made point, body or source is
// refused, and so is a hand-made inertial assertion.
use semdyn::semantics::{Marker, Inertial, Point, PointId, TagId};
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Boat;
impl Marker for Boat {
    const NAME: &'static str = "boat";
}
impl Point for Boat {
    const ID: TagId = TagId::of(semdyn::semantics::TagKind::Point, "boat");
    const TAG: PointId = <semdyn::semantics::World as Point>::TAG;
}
semdyn::tags! { body Cart; }
impl Inertial for Cart {}
fn main() {}
