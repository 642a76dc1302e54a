#![allow(dead_code)]
include!("support/vocabulary.rs");

// Zeros and identities relate a thing to itself: a zero twist of the tool relative to
// the world, or an identity pose between two frames, would be a claim made from
// nothing.
fn main() {
    let _ = Twist::<Ee, Tool, World, World>::zero();
    let _ = Pose::<ToolFrame, World>::identity();
    let _ = Position::<Ee, Wrist, World>::zero();
}
