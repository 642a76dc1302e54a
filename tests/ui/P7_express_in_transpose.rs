#![allow(dead_code)]
include!("support/vocabulary.rs");

// Re-expressing with the transpose (R_BW where R_WB was needed).
fn main() {
    let p_in_tool = pos::<Wrist, Elbow, ToolAxes>();
    let r_tool_world = orient::<World, ToolAxes>();
    let _ = p_in_tool.express_in(&r_tool_world);
}
