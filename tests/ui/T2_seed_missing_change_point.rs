#![allow(dead_code)]
include!("support/vocabulary.rs");

// The seed thesis's KDL recursion (section 3.3.2) with the change of point (3.17, 3.27)
// left out: the predecessor's twist and acceleration are still at joint_1.
fn main() {
    let v_prev = twist::<Joint1, Body1, World, Root1>(); // (3.16)
    let a_prev = accel::<Joint1, Body1, World, Root1, Spatial>(); // (3.26)
    let r_prev = orient::<Root1, Root2>();
    let v_joint = twist::<Joint2, Body2, Body1, Root2>(); // (3.15)
    let a_joint = accel::<Joint2, Body2, Body1, Root2, Spatial>(); // (3.25)
    let v_cc = v_prev.express_in(&r_prev);
    let _ = v_cc.compose(&v_joint);
    let a_cc = a_prev.express_in(&r_prev);
    let _ = a_cc.compose_moving(&twist::<Joint1, Body1, World, Root2>(), &a_joint, &twist::<Joint1, Body2, Body1, Root2>());
}
