#![allow(dead_code)]
include!("support/vocabulary.rs");

// Re-expressing a twist with the transpose of the rotation it needs.
fn main() {
    let v_in_tool = twist::<Ee, Tool, Base, ToolAxes>();
    let r_tool_world = orient::<World, ToolAxes>();
    let _ = v_in_tool.express_in(&r_tool_world);
}
