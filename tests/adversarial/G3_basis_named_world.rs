// G3: a basis marker named "world" is World's basis at runtime: a twist in camera axes re-typed as in world axes.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; basis CamAxes = "world"; }
fn main() {
    let v_cam = Twist::<Ee, Tool, World, CamAxes>::assume_from_raw(MotionCoords::zero());
    let v_world: Twist<Ee, Tool, World, World> = v_cam.erase().try_typed().unwrap();
    let _ = v_world;
}
