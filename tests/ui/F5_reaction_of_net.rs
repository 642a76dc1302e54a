#![allow(dead_code)]
include!("support/vocabulary.rs");

// The reaction of a resultant wrench: a net wrench has no single body to react on.
fn main() {
    let w = wrench::<Ee, Tool, Net, World>();
    let _ = w.reaction();
}
