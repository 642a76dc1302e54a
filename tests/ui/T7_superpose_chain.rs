#![allow(dead_code)]
include!("support/vocabulary.rs");

// `+` where a chain was meant (T7: superposition keeps identical tags only).
fn main() {
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let _ = v_link1_tool + v_base_link1;
    let _ = v_link1_tool + twist::<Wrist, Tool, Link1, ToolAxes>();
}
