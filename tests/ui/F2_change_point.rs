#![allow(dead_code)]
include!("support/vocabulary.rs");

// Moving a wrench with a position that does not start at its point, or in another basis.
fn main() {
    let w = wrench::<Ee, Tool, Net, World>();
    let _ = w.change_point(&pos::<Elbow, Wrist, World>());
    let _ = w.change_point(&pos::<Wrist, Ee, ToolAxes>());
}
