#![allow(dead_code)]
include!("support/vocabulary.rs");

// Summing wrenches taken about different points, on different bodies, from different
// sources, in different bases.
fn main() {
    let w = wrench::<Ee, Tool, Net, World>();
    let _ = w + wrench::<Wrist, Tool, Net, World>();
    let _ = w + wrench::<Ee, Link1, Net, World>();
    let _ = w + wrench::<Ee, Tool, Base, World>();
    let _ = w + wrench::<Ee, Tool, Net, ToolAxes>();
}
