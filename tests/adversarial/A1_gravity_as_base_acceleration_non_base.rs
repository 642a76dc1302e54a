// A1: gravity_as_base_acceleration is generic over any link: used for a non-base link it gives that link
// the acceleration -g, skipping the forward recursion (compose_moving) from the base.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::dynamics::rnea::gravity_as_base_acceleration_at_rest;
semdyn::tags! { link Base; link Forearm; }
fn main() {
    let g = Gravity::<Forearm>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    // SAFETY: the base is bolted to the floor.
    let fixed: Rigid<Base, World> = unsafe { Rigid::assume() };
    let a_forearm = gravity_as_base_acceleration_at_rest(&g, &fixed);
    let i = Inertia::<Forearm, Forearm, Forearm>::assume_from_raw(InertiaCoords::from_com(
        1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let f = i.newton_euler_at_rest(&a_forearm);
    let _ = f;
}
