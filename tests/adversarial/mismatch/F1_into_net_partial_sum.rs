// F1: into_net() on one contribution only (gravity), then used as the resultant of all wrenches on the
// arm (the hand's push is forgotten): typed Wrench<.., Net, ..> although it is a partial sum.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point P; body Arm; body Hand; }
fn main() {
    let gravity = Wrench::<P, Arm, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let _from_hand = Wrench::<P, Arm, Hand, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let resultant: NetWrench<P, Arm, World> = gravity.into_partial();
    let v = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords::zero());
    let _power = v.power(&resultant);
}
