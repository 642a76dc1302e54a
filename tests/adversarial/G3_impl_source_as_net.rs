// G3: implements Source by hand with SOURCE = NET: a gravity-only wrench crosses the boundary as the
// resultant (Wrench<.., Net, ..>).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
struct Gravity;
impl Marker for Gravity { const NAME: &'static str = "gravity"; }
impl Source for Gravity { const SOURCE: SourceId = SourceId::NET; }
semdyn::tags! { point Com; body Link; }
fn main() {
    let w_gravity = Wrench::<Com, Link, Gravity, World>::assume_from_raw(ForceCoords {
        moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let resultant: NetWrench<Com, Link, World> = w_gravity.erase().try_typed().unwrap();
    let _ = resultant;
}
