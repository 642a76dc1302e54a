#![allow(dead_code)]
include!("support/vocabulary.rs");

// Pairing a twist and a wrench at different points, in different bases, on different
// bodies; power relative to a moving body.
fn main() {
    let v = twist::<Ee, Tool, World, World>();
    let _ = v.dot(&wrench::<Wrist, Tool, Net, World>());
    let _ = v.dot(&wrench::<Ee, Tool, Net, ToolAxes>());
    let _ = v.dot(&wrench::<Ee, Link1, Net, World>());
    let _ = twist::<Ee, Tool, Link1, World>().power(&wrench::<Ee, Tool, Net, World>());
}
