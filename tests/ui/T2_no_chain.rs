#![allow(dead_code)]
include!("support/vocabulary.rs");

// Twists whose bodies do not chain: Link1 wrt Base, then Tool wrt Cart.
fn main() {
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_cart_tool = twist::<Ee, Tool, Cart, World>();
    let _ = v_base_link1.compose(&v_cart_tool);
}
