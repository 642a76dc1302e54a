#![allow(dead_code)]
include!("support/vocabulary.rs");

// Accelerations composed at different points, not chaining, in different bases.
fn main() {
    let a_base_link1 = accel::<Ee, Link1, Base, World, Spatial>();
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    let a_cart_tool = accel::<Wrist, Tool, Cart, ToolAxes, Spatial>();
    let _ = a_base_link1.compose_moving(&v_base_link1, &a_cart_tool, &v_link1_tool);
    // The coupling term of a pair that does not chain.
    let _ = v_base_link1.cross_motion(&twist::<Ee, Tool, Cart, World>());
}
