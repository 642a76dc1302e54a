#![allow(dead_code)]
include!("support/vocabulary.rs");

// Relabelling a reference body with a proof about other bodies, and chaining proofs
// that do not meet.
fn main() {
    let v = twist::<Ee, Tool, Link1, World>();
    let _ = v.rebase_rigid(&rigid::<Base, Cart>());
    let _ = v.rebody_rigid(&rigid::<Base, Cart>());
    let _ = rigid::<Tool, Link1>().then(rigid::<Base, Cart>());
}
