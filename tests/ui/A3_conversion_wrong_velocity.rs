#![allow(dead_code)]
include!("support/vocabulary.rs");

// Converting an acceleration's kind, or moving a classical one's point, needs the
// velocity of the same motion.
fn main() {
    let a = accel::<Ee, Tool, Base, World, Spatial>();
    let _ = a.to_classical(&twist::<Ee, Link1, Base, World>());
    let _ = a.to_classical(&twist::<Wrist, Tool, Base, World>());
    let classical = accel::<Ee, Tool, Base, World, Classical>();
    let _ = classical.to_spatial(&twist::<Ee, Tool, Cart, ToolAxes>());
    let _ = classical.change_point_with(
        &pos::<Wrist, Ee, World>(),
        &angular_velocity::<Link1, Base, World>(),
    );
}
