// PASS: orientation composition and change of frame / reference frame.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Lower; basis Base; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let r_upper_lower = Orientation::<Lower, Upper>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    let r_world_lower: Orientation<Lower, World> = r_world_upper * r_upper_lower;
    assert!((r_world_lower.angle() - 0.75).abs() < 1e-12);
    let r_base_world = Orientation::<World, Base>::assume_from_axis_angle(&Vector3::x_axis(), 0.1);
    let r_base_upper: Orientation<Upper, Base> = r_world_upper.change_ref_orientation_frame(&r_base_world);
    let r_world_lower2: Orientation<Lower, World> = r_world_upper.change_orientation_frame(&r_upper_lower);
    let _ = (r_base_upper, r_world_lower2);
}
