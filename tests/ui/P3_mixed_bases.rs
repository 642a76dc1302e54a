#![allow(dead_code)]
include!("support/vocabulary.rs");

// Components taken in different bases are added.
fn main() {
    let p_world_elbow = pos::<Elbow, World, World>();
    let p_elbow_wrist = pos::<Wrist, Elbow, ToolAxes>();
    let _ = p_world_elbow.compose(&p_elbow_wrist);
}
