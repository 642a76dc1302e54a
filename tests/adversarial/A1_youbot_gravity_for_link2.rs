// A1: youBot chain: link 2 gets the base's -g acceleration directly (gravity_as_base_acceleration::<ArmLink2>)
// instead of the recursion through joints 1 and 2.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::{backward_step, forward_step, forward_step_at_rest};
use semdyn::dynamics::gravity_as_base_acceleration;
use semdyn::youbot::chain::{ArmChain, ArmLink0, ArmLink1, ArmLink2, ArmLink3, ArmLink4, ArmLink5};

fn x<C: Frame, P: Frame>(z: f64) -> Pose<C, P> {
    Pose::assume_from_raw(PoseCoords { rotation: Rotation3::identity(), translation: Vector3::new(0.0, 0.0, z) })
}
fn revolute<C: Point + Body + Basis, P: Body>() -> MotionSubspace<C, C, P, C> {
    MotionSubspace::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::zeros() })
}
fn main() {
    let g = Gravity::<ArmLink2>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    // SAFETY: the arm's base (link 0) is bolted to the floor.
    let fixed: Rigid<ArmLink0, World> = unsafe { Rigid::assume() };
    let a2 = gravity_as_base_acceleration(&g, &fixed);
    let v2 = Twist::<ArmLink2, ArmLink2, World, ArmLink2>::assume_from_raw(MotionCoords::zero());
    let x_23: Pose<ArmLink3, ArmLink2> = x(0.15);
    let (v3, a3) = forward_step(&x_23, &v2, &a2, &revolute::<ArmLink3, ArmLink2>(), 0.0, 0.0);
    let _ = (v3, a3);
}
