#![allow(dead_code)]
include!("support/vocabulary.rs");

// Inertia shifted with the wrong position, summed about different points / bases /
// bodies, and lumped with a proof about another body.
fn main() {
    let i = inertia::<Tool, Ee, World>();
    let _ = i.change_point(&pos::<Elbow, Wrist, ToolAxes>());
    let _ = i + inertia::<Link1, Wrist, ToolAxes>();
    let _ = i.lump_into(&rigid::<Link1, Base>());
}
