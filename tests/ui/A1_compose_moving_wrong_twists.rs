#![allow(dead_code)]
include!("support/vocabulary.rs");

// compose_moving needs the twist of each acceleration's own motion: v_ED with a_ED and
// v_DC with a_DC, at their point, in their basis.
fn main() {
    let a_base_link1 = accel::<Ee, Link1, Base, World, Spatial>();
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>();
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    // The two twists swapped.
    let _ = a_base_link1.compose_moving(&v_link1_tool, &a_link1_tool, &v_base_link1);
    // A twist at another point, and one in another basis.
    let _ = a_base_link1.compose_moving(
        &twist::<Wrist, Link1, Base, World>(),
        &a_link1_tool,
        &twist::<Ee, Tool, Link1, ToolAxes>(),
    );
}
