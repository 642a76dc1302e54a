#![allow(dead_code)]
include!("support/vocabulary.rs");

// Cross products of vectors at different points or in different bases, and the force
// cross product with the momentum of another motion.
fn main() {
    let v = twist::<Ee, Link1, Base, World>();
    let _ = v.cross_motion(&twist::<Wrist, Tool, Link1, ToolAxes>());
    let h = inertia::<Tool, Wrist, ToolAxes>().momentum(&twist::<Wrist, Tool, Cart, ToolAxes>());
    let _ = v.cross_force(&h);
}
