#![allow(dead_code)]
include!("support/vocabulary.rs");

// The right operand is relative to another point than the left operand's point.
fn main() {
    let p_world_elbow = pos::<Elbow, World, World>();
    let p_wrist_ee = pos::<Ee, Wrist, World>();
    let _ = p_world_elbow.compose(&p_wrist_ee);
}
