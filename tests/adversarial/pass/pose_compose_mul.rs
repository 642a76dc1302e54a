// PASS: poses composed with compose() and `*` in matrix order.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords {
        rotation: Rotation3::from_axis_angle(&Vector3::z_axis(), 0.5), translation: Vector3::new(0.0, 0.0, 1.0) });
    let x_base_tool = Pose::<Tool, Base>::assume_from_raw(PoseCoords {
        rotation: Rotation3::identity(), translation: Vector3::new(0.2, 0.0, 0.0) });
    let a: Pose<Tool, World> = x_world_base.compose(&x_base_tool);
    let b: Pose<Tool, World> = x_world_base * x_base_tool;
    assert_eq!(a, b);
    let back: Pose<World, Tool> = a.inverse();
    let _ = back;
}
