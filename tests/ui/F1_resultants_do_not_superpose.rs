#![allow(dead_code)]
include!("support/vocabulary.rs");

// A resultant (by Net) comes only from Newton–Euler: two resultants do not add, and a
// partial sum is not one.
fn main() {
    let net = wrench::<Ee, Tool, Net, World>();
    let _ = net + net;
    let partial = wrench::<Ee, Tool, Base, World>().into_partial();
    let _ = net + partial;
}
