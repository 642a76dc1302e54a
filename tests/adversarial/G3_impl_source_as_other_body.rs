// G3: implements Source by hand claiming another body's runtime tag: after erase()/try_typed() the
// wrench is 'exerted by Hand' and has a reaction on Hand.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Spring;
semdyn::tags! { point P; body Arm; body Hand; }
impl Marker for Spring { const NAME: &'static str = "spring"; }
impl Source for Spring { const SOURCE: SourceId = SourceId::body(<Hand as Body>::TAG); }
fn main() {
    let w = Wrench::<P, Arm, Spring, World>::assume_from_raw(ForceCoords::zero());
    let by_hand: Wrench<P, Arm, Hand, World> = w.erase().try_typed().unwrap();
    let on_hand = by_hand.reaction();
    let _ = on_hand;
}
