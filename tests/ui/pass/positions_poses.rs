//! The correct forms of the position, orientation and pose rules compile.
#![allow(dead_code)]
include!("../support/vocabulary.rs");

fn main() {
    // P1, P2 (matrix order), P3, P5, P6, P7.
    let p_world_elbow = pos::<Elbow, World, World>();
    let p_elbow_wrist = pos::<Wrist, Elbow, World>();
    let p_world_wrist: Position<Wrist, World, World> = p_world_elbow.compose(&p_elbow_wrist);
    let _: Position<World, Wrist, World> = p_world_wrist.inverse();
    let _: Position<Ee, World, World> = p_world_wrist.change_point(&pos::<Ee, Wrist, World>());
    let _: Position<Wrist, Ee, World> = p_world_wrist.change_ref_point(&pos::<World, Ee, World>());
    let _: Position<Wrist, World, ToolAxes> = p_world_wrist.express_in(&orient::<World, ToolAxes>());
    let _: Position<Ee, L2, L2> = pos::<Ee, L1, L1>().transform_by(&pose::<L1, L2>());
    // O1, O2, O4.
    let r_world_base = orient::<BaseAxes, World>();
    let r_base_tool = orient::<ToolAxes, BaseAxes>();
    let _ = r_world_base.compose(&r_base_tool);
    let _ = r_world_base * r_base_tool;
    let _ = r_world_base.change_orientation_frame(&orient::<L1, BaseAxes>());
    let _ = r_world_base.change_ref_orientation_frame(&orient::<World, L2>());
    let _ = r_world_base.inverse();
    // X1, X2.
    let x_l1_l2: Pose<L2, L1> = Pose::from_parts(&orient::<L2, L1>(), &pos::<L2, L1, L1>());
    let x_world_l1 = pose::<L1, World>();
    let _: Pose<L2, World> = x_world_l1.compose(&x_l1_l2);
    let _: Pose<L2, World> = x_world_l1 * x_l1_l2;
    let _: Pose<World, L2> = (x_world_l1 * x_l1_l2).inverse();
    let _: Pose<ToolFrame, L1> = pose::<ToolFrame, L1>();
}
