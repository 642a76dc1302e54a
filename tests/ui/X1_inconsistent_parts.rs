#![allow(dead_code)]
include!("support/vocabulary.rs");

// A pose stitched from a position and an orientation about other frames (every part wrong).
fn main() {
    let r = orient::<BaseAxes, ToolAxes>();
    let p = pos::<Wrist, Elbow, BaseAxes>();
    let _ = semdyn::semantics::Pose::<L2, L1>::from_parts(&r, &p);
}
