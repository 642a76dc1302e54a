// O2: orientation compose in the reversed order.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Lower; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let r_upper_lower = Orientation::<Lower, Upper>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    let r = r_upper_lower.compose(&r_world_upper);
    let _ = r;
}
