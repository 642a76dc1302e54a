#![allow(dead_code)]
include!("support/vocabulary.rs");

// Orientations whose middle frames do not match, with compose and with `*`.
fn main() {
    let r_world_base = orient::<BaseAxes, World>();
    let r_l1_tool = orient::<ToolAxes, L1>();
    let _ = r_world_base.compose(&r_l1_tool);
    let _ = r_world_base * r_l1_tool;
}
