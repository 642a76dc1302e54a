#![allow(dead_code)]
include!("support/vocabulary.rs");

// Poses whose middle frames do not match, with compose and with `*`.
fn main() {
    let x_world_l1 = pose::<L1, World>();
    let x_l2_l3 = pose::<L3, L2>();
    let _ = x_world_l1.compose(&x_l2_l3);
    let _ = x_world_l1 * x_l2_l3;
}
