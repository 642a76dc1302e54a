// G3/T5: checked twin express_in_unchecked with the transpose: no error.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Wrist; body Hand; basis HandAxes; }
fn main() {
    let v = Twist::<Wrist, Hand, World, World>::assume_from_raw(MotionCoords::zero()).erase();
    let r_world_hand = Orientation::<HandAxes, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.3).erase();
    let v2 = v.express_in_unchecked(&r_world_hand);
    let _ = v2;
}
