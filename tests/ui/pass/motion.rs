//! The correct forms of the twist, velocity and acceleration rules compile.
#![allow(dead_code)]
include!("../support/vocabulary.rs");

fn main() {
    // T1, T2 (matrix order), T3, T4, T5, T6, T7, T8.
    let v_base_link1 = twist::<Ee, Link1, Base, World>();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>();
    let v_base_tool: Twist<Ee, Tool, Base, World> = v_base_link1.compose(&v_link1_tool);
    let _: Twist<Ee, Base, Tool, World> = v_base_tool.inverse();
    let _: Twist<Ee, Link1, Base, World> =
        Twist::from_parts(&v_base_link1.linear(), &v_base_link1.angular());
    let _: Twist<Wrist, Tool, Base, World> = v_base_tool.change_point(&pos::<Wrist, Ee, World>());
    let _: Twist<Ee, Tool, Base, ToolAxes> = v_base_tool.express_in(&orient::<World, ToolAxes>());
    let _: Twist<L2, Tool, Base, L2> = twist::<L1, Tool, Base, L1>().transform_by(&pose::<L1, L2>());
    let _: Twist<Ee, Tool, Cart, World> = v_base_tool.rebase_rigid(&rigid::<Base, Cart>());
    let _: Twist<Ee, Cart, Base, World> = v_base_tool.rebody_rigid(&rigid::<Tool, Cart>());
    let _ = rigid::<Tool, Link1>().then(rigid::<Link1, Base>());
    // Superposition of identical tags, also annotated, and with `+=`.
    let mut sum: Twist<Ee, Tool, Base, World> = v_base_tool + v_base_tool;
    sum += v_base_tool;
    let _ = sum;
    // A joint's subspace times its rate is its twist; zeros relate a body to itself.
    let s = MotionSubspace::<L2, L2, L1, L2>::assume_from_raw(MotionCoords::zero());
    let _: Twist<L2, L2, L1, L2> = s * -2.0;
    let _: Acceleration<L2, L2, L1, L2> = s.acceleration(0.5);
    let _: Twist<L2, L2, L1, L2> = s.transform_by(&pose::<L2, L2>()) * 1.0;
    let _ = Twist::<Ee, Tool, Tool, World>::zero();
    let _ = Acceleration::<Ee, Tool, Tool, World>::zero();
    let coupling: Term<Acceleration<Ee, Tool, Base, World>> = v_base_link1.cross_motion(&v_link1_tool);
    let _ = coupling + coupling;
    let _: Term<Acceleration<Ee, Tool, Base, World>> = [coupling, coupling].into_iter().sum();
    let h = inertia::<Tool, Ee, World>().momentum(&twist::<Ee, Tool, World, World>());
    let _ = twist::<Ee, Tool, World, World>().cross_force(&h);
    // V1, V2, W1, W2.
    let pv: PointVelocity<Ee, Tool, Base, World> =
        point_velocity::<Ee, Link1, Base, World>().compose(&point_velocity::<Ee, Tool, Link1, World>());
    let _ = pv.inverse();
    let _ = pv.express_in(&orient::<World, ToolAxes>());
    let av: AngularVelocity<Tool, Base, World> =
        angular_velocity::<Link1, Base, World>().compose(&angular_velocity::<Tool, Link1, World>());
    let _ = av.inverse();
    // A1, A3.
    let a_base_link1 = accel::<Ee, Link1, Base, World, Spatial>();
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>();
    let a_base_tool: Acceleration<Ee, Tool, Base, World> =
        a_base_link1.compose_moving(&v_base_link1, &a_link1_tool, &v_link1_tool);
    let classical: Acceleration<Ee, Tool, Base, World, Classical> =
        a_base_tool.to_classical(&v_base_tool);
    let _: Acceleration<Wrist, Tool, Base, World, Classical> =
        classical.change_point_with(&pos::<Wrist, Ee, World>(), &v_base_tool.angular());
    let _: Acceleration<Ee, Tool, Base, World> = classical.to_spatial(&v_base_tool);
    let _ = a_base_tool.change_point(&pos::<Wrist, Ee, World>());
    let _ = a_base_tool + a_base_tool;
    // At rest: a zero twist proves it, and Newton–Euler drops the gyroscopic term.
    let still = Twist::<Ee, Tool, Base, World>::assume_from_raw(MotionCoords::zero());
    let at_rest = AtRest::new(&a_base_tool, &still).expect("the twist is zero");
    let _ = at_rest.as_coords();
}
