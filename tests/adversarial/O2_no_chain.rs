// O2: composes orientations whose middle frames differ.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Lower; basis Hand; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let r_lower_hand = Orientation::<Hand, Lower>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    let r = r_world_upper.compose(&r_lower_hand);
    let _ = r;
}
