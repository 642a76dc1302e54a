#![allow(dead_code)]
include!("support/vocabulary.rs");

// De Laet child-first order: compose(Position(e|C,f|D), Position(f|D,g|E)).
fn main() {
    let p_elbow_wrist = pos::<Wrist, Elbow, World>();
    let p_world_elbow = pos::<Elbow, World, World>();
    let _ = p_elbow_wrist.compose(&p_world_elbow);
}
