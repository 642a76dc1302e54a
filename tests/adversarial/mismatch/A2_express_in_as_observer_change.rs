// A2: expects express_in (a change of coordinates) to change the observer, result annotated.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Disc; body Bead; basis DiscAxes; }
fn main() {
    let a_wb = Acceleration::<P, Bead, World, World>::assume_from_raw(MotionCoords::zero());
    let r = Orientation::<World, DiscAxes>::assume_from_axis_angle(&Vector3::z_axis(), 0.3);
    let a_db: Acceleration<P, Bead, Disc, DiscAxes> = a_wb.express_in(&r);
    let _ = a_db;
}
