// F2: wrench change_point with the helper in another basis.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; basis LinkAxes; }
fn main() {
    let w = Wrench::<Com, Link, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let p = Position::<Joint, Com, LinkAxes>::assume_from_raw(Vector3::new(-0.5, 0.0, 0.0));
    let _ = w.change_point(&p);
}
