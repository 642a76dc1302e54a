#![allow(dead_code)]
include!("support/vocabulary.rs");

// change_ref_point with a helper that is not the current reference point, another basis,
// and transform_by with a pose whose origin is not the reference point.
fn main() {
    let p_elbow_wrist = pos::<Wrist, Elbow, L1>();
    let _ = p_elbow_wrist.change_ref_point(&pos::<Ee, World, L1>());
    let _ = p_elbow_wrist.change_ref_point(&pos::<Elbow, World, ToolAxes>());
    let _ = p_elbow_wrist.transform_by(&pose::<L1, L2>());
}
