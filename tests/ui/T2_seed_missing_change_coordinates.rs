#![allow(dead_code)]
include!("support/vocabulary.rs");

// The seed thesis's KDL recursion (section 3.3.2) with the change of coordinates (3.19,
// 3.29) left out: the predecessor's twist and acceleration are still in [root_1].
fn main() {
    let v_prev = twist::<Joint1, Body1, World, Root1>(); // (3.16)
    let a_prev = accel::<Joint1, Body1, World, Root1, Spatial>(); // (3.26)
    let p_joint = pos::<Joint2, Joint1, Root1>();
    let v_joint = twist::<Joint2, Body2, Body1, Root2>(); // (3.15)
    let a_joint = accel::<Joint2, Body2, Body1, Root2, Spatial>(); // (3.25)
    let v_cp = v_prev.change_point(&p_joint);
    let _ = v_cp.compose(&v_joint);
    let a_cp = a_prev.change_point(&p_joint);
    let _ = a_cp.compose_moving(&v_cp, &a_joint, &twist::<Joint2, Body2, Body1, Root1>());
}
