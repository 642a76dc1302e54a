// T5: express_in with R_world_hand where R_hand_world is needed (NOTATION.md section 5 without .inverse()).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; body Hand; basis HandAxes; }
fn main() {
    let v = Twist::<Wrist, Hand, World, World>::assume_from_raw(MotionCoords { angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::new(0.1, 0.0, 0.0) });
    let r_world_hand = Orientation::<HandAxes, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.3);
    let v_in_hand = v.express_in(&r_world_hand);
    let _ = v_in_hand;
}
