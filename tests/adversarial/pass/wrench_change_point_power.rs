// PASS: wrench moved to the twist's point, then paired (power) relative to World.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; }
fn main() {
    let w_com = NetWrench::<Com, Link, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let p_com_joint = Position::<Joint, Com, World>::assume_from_raw(Vector3::new(-0.5, 0.0, 0.0));
    let w_joint = w_com.change_point(&p_com_joint);
    assert!((w_joint.as_coords().moment.y - 9.81 * 0.5).abs() < 1e-12);
    let v = Twist::<Joint, Link, World, World>::assume_from_raw(MotionCoords { angular: Vector3::y(), linear: Vector3::zeros() });
    let p = v.power(&w_joint);
    assert!((p - 9.81 * 0.5).abs() < 1e-12);
}
