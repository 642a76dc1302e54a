// F3: wrench express_in with the transpose.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Link; basis LinkAxes; }
fn main() {
    let w = Wrench::<P, Link, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let r_world_link = Orientation::<LinkAxes, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.4);
    let _ = w.express_in(&r_world_link);
}
