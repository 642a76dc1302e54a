#![allow(dead_code)]
include!("support/vocabulary.rs");

// Classical accelerations composed or shifted like spatial ones, and kinds mixed in `+`.
fn main() {
    let a_classical = accel::<Ee, Link1, Base, World, Classical>();
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>();
    let _ = a_classical.compose_moving(&v_base_link1, &a_link1_tool, &v_link1_tool);
    let _ = a_classical.change_point(&pos::<Wrist, Ee, World>());
    let _ = accel::<Ee, Link1, Base, World, Spatial>() + a_classical;
}
