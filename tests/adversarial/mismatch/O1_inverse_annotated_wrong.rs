// O1: annotates the inverse orientation with the original tags.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Hand; }
fn main() {
    let r_world_hand = Orientation::<Hand, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.7);
    let r: Orientation<Hand, World> = r_world_hand.inverse();
    let _ = r;
}
