#![allow(dead_code)]
include!("support/vocabulary.rs");

// "Composition of twists with different velocity reference points" (grs wiki).
fn main() {
    let v_base_link1 = twist::<Wrist, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    let _ = v_base_link1.compose(&v_link1_tool);
}
