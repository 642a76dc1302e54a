// O4: change_ref_orientation_frame with the orientation of the wrong frame (reversed helper).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Base; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    // needs Orientation<World, Base>; passes Orientation<Base, World>
    let r_world_base = Orientation::<Base, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    let r_base_upper: Orientation<Upper, Base> = r_world_upper.change_ref_orientation_frame(&r_world_base);
    let _ = r_base_upper;
}
