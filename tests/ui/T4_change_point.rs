#![allow(dead_code)]
include!("support/vocabulary.rs");

// change_point with the position the wrong way round (old relative to new), and in
// another basis.
fn main() {
    let v = twist::<Wrist, Link1, Base, World>();
    let p_ee_wrist = pos::<Wrist, Ee, World>();
    let _ = v.change_point(&p_ee_wrist);
    let _ = v.change_point(&pos::<Ee, Wrist, ToolAxes>());
}
