#![allow(dead_code)]
include!("support/vocabulary.rs");

// "Composition of relations expressed in different coordinate frames" (grs wiki).
fn main() {
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, ToolAxes>();
    let _ = v_base_link1.compose(&v_link1_tool);
}
