// T3: Twist::from_parts with the angular velocity in the tool axes, result annotated in world axes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; basis ToolAxes; }
fn main() {
    let lin = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero()).linear();
    let ang = AngularVelocity::<Tool, World, ToolAxes>::assume_from_raw(Vector3::z());
    let v: Twist<Ee, Tool, World, World> = Twist::from_parts(&lin, &ang);
    let _ = v;
}
