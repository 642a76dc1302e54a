#![allow(dead_code)]
include!("support/vocabulary.rs");

// Newton-Euler with motion at another point, of another body, in another basis, relative
// to a moving body, and with twist and acceleration relative to different bodies.
fn main() {
    let i = inertia::<Tool, Ee, World>();
    let a = accel::<Ee, Tool, World, World, Spatial>();
    let _ = i.newton_euler(&twist::<Wrist, Link1, World, ToolAxes>(), &a);
    let _ = i.newton_euler(&twist::<Ee, Tool, Link1, World>(), &accel::<Ee, Tool, Link1, World, Spatial>());
    let _ = i.newton_euler(&twist::<Ee, Tool, World, World>(), &accel::<Ee, Tool, Cart, World, Spatial>());
}
