#![allow(dead_code)]
include!("support/vocabulary.rs");

// change_point with a helper that does not start at the current point, or in another basis.
fn main() {
    let p_world_elbow = pos::<Elbow, World, World>();
    let _ = p_world_elbow.change_point(&pos::<Ee, Wrist, World>());
    let _ = p_world_elbow.change_point(&pos::<Wrist, Elbow, ToolAxes>());
}
