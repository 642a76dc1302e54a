// The kind traits are sealed: a body's runtime tag (and its inertial flag) cannot be
// set by hand, so no marker can impersonate the world.
use semdyn::semantics::{Body, BodyId, Marker, Point, TagId, World};
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Boat;
impl Marker for Boat {
    const NAME: &'static str = "boat";
}
impl Body for Boat {
    const INERTIAL: bool = true;
    const ID: TagId = <World as Body>::ID;
    const TAG: BodyId = <World as Body>::TAG;
}
impl Point for Boat {}
fn main() {}
