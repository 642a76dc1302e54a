// T4/T5: an identity pose between two different frames from model::rotation::pose moves a twist to
// another point with no offset (transform_by with a made-up pose).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::model::rotation;
semdyn::tags! { link Hand; link Tcp; }
fn main() {
    let v_hand = Twist::<Hand, Hand, World, Hand>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() });
    let same_place: Pose<Hand, Tcp> = rotation::pose(Vector3::zeros(), Rotation3::identity()); // the TCP is 0.2 m away
    let v_tcp: Twist<Tcp, Hand, World, Tcp> = v_hand.transform_by(&same_place);
    let _ = v_tcp;
}
