#![allow(dead_code)]
include!("support/vocabulary.rs");

// The force transform with a pose whose origin is not the wrench's point, or whose
// axes are not its basis; and re-expressing with the transpose.
fn main() {
    let x_l1_l2 = pose::<L2, L1>();
    let _ = wrench::<Ee, Tool, Net, L2>().transform_by(&x_l1_l2);
    let _ = wrench::<L2, Tool, Net, World>().transform_by(&x_l1_l2);
    let _ = wrench::<Ee, Tool, Net, ToolAxes>().express_in(&orient::<World, ToolAxes>());
}
