#![allow(dead_code)]
include!("support/vocabulary.rs");

// A twist glued from an angular velocity and a point velocity of unrelated motions.
fn main() {
    let w = angular_velocity::<Tool, Link1, ToolAxes>();
    let v = point_velocity::<Ee, Link1, Base, World>();
    let _ = semdyn::semantics::Twist::from_parts(&v, &w);
}
