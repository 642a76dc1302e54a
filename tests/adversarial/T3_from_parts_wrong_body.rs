// T3: Twist::from_parts with the angular velocity of another body.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Arm; }
fn main() {
    let lin = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero()).linear();
    let ang = AngularVelocity::<Arm, World, World>::assume_from_raw(Vector3::z());
    let v = Twist::from_parts(&lin, &ang);
    let _ = v;
}
