#![allow(dead_code)]
include!("support/vocabulary.rs");

// change_orientation_frame / change_ref_orientation_frame with the wrong helper.
fn main() {
    let r_world_base = orient::<BaseAxes, World>();
    let _ = r_world_base.change_orientation_frame(&orient::<ToolAxes, L1>());
    let _ = r_world_base.change_ref_orientation_frame(&orient::<L1, L2>());
}
