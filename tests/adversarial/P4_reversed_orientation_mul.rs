// P4: orientations multiplied child-first (R_upper_lower * R_world_upper).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Lower; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let r_upper_lower = Orientation::<Lower, Upper>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    let r_world_lower: Orientation<Lower, World> = r_upper_lower * r_world_upper;
    let _ = r_world_lower;
}
