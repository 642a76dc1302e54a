#![allow(dead_code)]
include!("support/vocabulary.rs");

// A Plücker transform applied to a twist that is not at the pose frame's origin
// (KDL Frame*Twist changes point and basis together), and one in another basis.
fn main() {
    let v = twist::<Wrist, Tool, Base, L2>();
    let x_l1_l2 = pose::<L2, L1>();
    let _ = v.transform_by(&x_l1_l2);
    let _ = twist::<L2, Tool, Base, ToolAxes>().transform_by(&x_l1_l2);
}
