#![allow(dead_code)]
include!("support/vocabulary.rs");

// Point velocities of different points, that do not chain, in different bases.
fn main() {
    let v_base_link1 = point_velocity::<Ee, Link1, Base, World>();
    let _ = v_base_link1.compose(&point_velocity::<Wrist, Tool, Link1, World>());
    let _ = v_base_link1.compose(&point_velocity::<Ee, Tool, Cart, World>());
    let _ = v_base_link1.compose(&point_velocity::<Ee, Tool, Link1, ToolAxes>());
}
