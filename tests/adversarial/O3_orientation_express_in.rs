// O3: tries to re-express an orientation in another basis (an orientation is always in its reference frame).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { basis Upper; basis Hand; }
fn main() {
    let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    let r_hand_world = Orientation::<World, Hand>::assume_from_axis_angle(&Vector3::x_axis(), 0.1);
    let r = r_world_upper.express_in(&r_hand_world);
    let _ = r;
}
