#![allow(dead_code)]
include!("support/vocabulary.rs");

// Angular velocities whose bodies do not chain, and in different bases.
fn main() {
    let w_base_link1 = angular_velocity::<Link1, Base, World>();
    let w_cart_tool = angular_velocity::<Tool, Cart, World>();
    let _ = w_base_link1.compose(&w_cart_tool);
    let _ = w_base_link1.compose(&angular_velocity::<Tool, Link1, ToolAxes>());
}
