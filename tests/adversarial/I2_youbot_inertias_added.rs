// I2: youBot chain: adds link 2's and link 3's inertias (each about its own origin).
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
    let arm = ArmChain::new(&semdyn::youbot::reference::store_model().unwrap()).unwrap();
    let _ = *arm.inertia2() + *arm.inertia3();
}
