//! Runtime twins of the compile-fail cases: for every `tests/ui/<RULE>_<what>.rs` there
//! is a test `<rule>_<what>` here that builds the same operands (from the shared
//! vocabulary), erases them into the checked world and makes the same calls, asserting
//! that each returns `Err(SemanticError)` naming the same rule and the same check.
//! `tests/ui.rs` checks that no compile-fail case lacks its twin.
#![allow(dead_code)]
include!("ui/support/vocabulary.rs");

use semdyn::checked::SemanticError;

/// The rule and check of the error a checked operation must return.
#[track_caller]
fn fails<T: core::fmt::Debug>(result: Result<T, SemanticError>) -> (RuleId, &'static str) {
    let err = result.expect_err("the checked operation must reject the operands");
    // Every error renders; the message starts with the rule it names.
    assert!(err.to_string().starts_with(err.rule().as_str()), "{err}");
    (err.rule(), err.check().witness)
}

#[test]
fn p2_no_chain() {
    let p_world_elbow = pos::<Elbow, World, World>().erase();
    let p_wrist_ee = pos::<Ee, Wrist, World>().erase();
    assert_eq!(
        fails(p_world_elbow.compose(&p_wrist_ee)),
        (RuleId::P2, "P2Chain")
    );
}

#[test]
fn p3_mixed_bases() {
    let p_world_elbow = pos::<Elbow, World, World>().erase();
    let p_elbow_wrist = pos::<Wrist, Elbow, ToolAxes>().erase();
    assert_eq!(
        fails(p_world_elbow.compose(&p_elbow_wrist)),
        (RuleId::P3, "P3Basis")
    );
}

#[test]
fn p4_reversed_order() {
    let p_elbow_wrist = pos::<Wrist, Elbow, World>().erase();
    let p_world_elbow = pos::<Elbow, World, World>().erase();
    // The checked twin sees that the other order would chain, and says so.
    assert_eq!(
        fails(p_elbow_wrist.compose(&p_world_elbow)),
        (RuleId::P4, "P4Order")
    );
    assert!(p_world_elbow.compose(&p_elbow_wrist).is_ok());
}

#[test]
fn p5_change_point() {
    let p = pos::<Elbow, World, World>().erase();
    assert_eq!(
        fails(p.change_point(&pos::<Ee, Wrist, World>().erase())),
        (RuleId::P5, "P5Point")
    );
    assert_eq!(
        fails(p.change_point(&pos::<Wrist, Elbow, ToolAxes>().erase())),
        (RuleId::P5, "P5Basis")
    );
}

#[test]
fn p6_change_ref_point() {
    let p = pos::<Wrist, Elbow, L1>().erase();
    assert_eq!(
        fails(p.change_ref_point(&pos::<Ee, World, L1>().erase())),
        (RuleId::P6, "P6RefPoint")
    );
    assert_eq!(
        fails(p.change_ref_point(&pos::<Elbow, World, ToolAxes>().erase())),
        (RuleId::P6, "P6Basis")
    );
    assert_eq!(
        fails(p.transform_by(&pose::<L1, L2>().erase())),
        (RuleId::P6, "P6RefPoint")
    );
}

#[test]
fn p7_express_in_transpose() {
    let p = pos::<Wrist, Elbow, ToolAxes>().erase();
    let r_tool_world = orient::<World, ToolAxes>().erase();
    assert_eq!(fails(p.express_in(&r_tool_world)), (RuleId::P7, "P7Basis"));
    assert!(p.express_in(&r_tool_world.inverse()).is_ok());
}

#[test]
fn o2_no_chain() {
    let r_world_base = orient::<BaseAxes, World>().erase();
    let r_l1_tool = orient::<ToolAxes, L1>().erase();
    assert_eq!(
        fails(r_world_base.compose(&r_l1_tool)),
        (RuleId::O2, "O2Chain")
    );
}

#[test]
fn o4_change_frame() {
    let r = orient::<BaseAxes, World>().erase();
    assert_eq!(
        fails(r.change_orientation_frame(&orient::<ToolAxes, L1>().erase())),
        (RuleId::O4, "O4Frame")
    );
    assert_eq!(
        fails(r.change_ref_orientation_frame(&orient::<L1, L2>().erase())),
        (RuleId::O4, "O4RefFrame")
    );
}

#[test]
fn x1_inconsistent_parts() {
    use semdyn::checked::DynPose;
    let (l1, l2) = (<L1 as Frame>::TAG, <L2 as Frame>::TAG);
    let good_r = orient::<L2, L1>().erase();
    let good_p = pos::<L2, L1, L1>().erase();
    assert!(DynPose::from_parts(l2, l1, &good_r, &good_p).is_ok());
    let cases = [
        (orient::<BaseAxes, L1>().erase(), good_p, "X1Axes"),
        (orient::<L2, ToolAxes>().erase(), good_p, "X1RefAxes"),
        (good_r, pos::<Wrist, L1, L1>().erase(), "X1Origin"),
        (good_r, pos::<L2, Elbow, L1>().erase(), "X1RefOrigin"),
        (good_r, pos::<L2, L1, BaseAxes>().erase(), "X1Basis"),
    ];
    for (r, p, check) in cases {
        assert_eq!(
            fails(DynPose::from_parts(l2, l1, &r, &p)),
            (RuleId::X1, check)
        );
    }
}

#[test]
fn x2_no_chain() {
    let x_world_l1 = pose::<L1, World>().erase();
    let x_l2_l3 = pose::<L3, L2>().erase();
    assert_eq!(fails(x_world_l1.compose(&x_l2_l3)), (RuleId::X2, "X2Chain"));
}

#[test]
fn v2_point_velocity() {
    let v = point_velocity::<Ee, Link1, Base, World>().erase();
    let cases = [
        (
            point_velocity::<Wrist, Tool, Link1, World>().erase(),
            "V2Point",
        ),
        (point_velocity::<Ee, Tool, Cart, World>().erase(), "V2Chain"),
        (
            point_velocity::<Ee, Tool, Link1, ToolAxes>().erase(),
            "V2Basis",
        ),
    ];
    for (rhs, check) in cases {
        assert_eq!(fails(v.compose(&rhs)), (RuleId::V2, check));
    }
}

#[test]
fn w2_angular_velocity() {
    let w_base_link1 = angular_velocity::<Link1, Base, World>().erase();
    let w_link1_tool = angular_velocity::<Tool, Link1, World>().erase();
    // Reversed order: the twin names P4, the order rule every chain check enforces.
    assert_eq!(
        fails(w_link1_tool.compose(&w_base_link1)),
        (RuleId::P4, "P4Order")
    );
    // Not chaining at all is W2's own check.
    let w_cart_tool = angular_velocity::<Tool, Cart, World>().erase();
    assert_eq!(
        fails(w_base_link1.compose(&w_cart_tool)),
        (RuleId::W2, "W2Chain")
    );
    assert_eq!(
        fails(w_base_link1.compose(&angular_velocity::<Tool, Link1, ToolAxes>().erase())),
        (RuleId::W2, "W2Basis")
    );
}

#[test]
fn t2_point_mismatch() {
    let v_base_link1 = twist::<Wrist, Link1, Base, World>().erase();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>().erase();
    let err = v_base_link1.compose(&v_link1_tool).unwrap_err();
    assert_eq!(err.rule(), RuleId::T2);
    assert_eq!(
        err.to_string(),
        "T2: cannot compose Twist(wrist|link1, base, [world]) with \
         Twist(ee|tool, link1, [world]): velocity reference points differ (wrist != ee)"
    );
}

#[test]
fn t2_no_chain() {
    let v_base_link1 = twist::<Ee, Link1, Base, World>().erase();
    let v_cart_tool = twist::<Ee, Tool, Cart, World>().erase();
    assert_eq!(
        fails(v_base_link1.compose(&v_cart_tool)),
        (RuleId::T2, "T2Chain")
    );
}

#[test]
fn t2_mixed_bases() {
    let v_base_link1 = twist::<Ee, Link1, Base, World>().erase();
    let v_link1_tool = twist::<Ee, Tool, Link1, ToolAxes>().erase();
    assert_eq!(
        fails(v_base_link1.compose(&v_link1_tool)),
        (RuleId::T2, "T2Basis")
    );
}

#[test]
fn t3_inconsistent_parts() {
    use semdyn::checked::DynTwist;
    let v = point_velocity::<Ee, Link1, Base, World>().erase();
    let cases = [
        (angular_velocity::<Tool, Base, World>().erase(), "T3Body"),
        (
            angular_velocity::<Link1, Cart, World>().erase(),
            "T3RefBody",
        ),
        (
            angular_velocity::<Link1, Base, ToolAxes>().erase(),
            "T3Basis",
        ),
    ];
    for (w, check) in cases {
        assert_eq!(fails(DynTwist::from_parts(&v, &w)), (RuleId::T3, check));
    }
}

#[test]
fn t4_change_point() {
    let v = twist::<Wrist, Link1, Base, World>().erase();
    assert_eq!(
        fails(v.change_point(&pos::<Wrist, Ee, World>().erase())),
        (RuleId::T4, "T4Point")
    );
    assert_eq!(
        fails(v.change_point(&pos::<Ee, Wrist, ToolAxes>().erase())),
        (RuleId::T4, "T4Basis")
    );
}

#[test]
fn t5_express_in_transpose() {
    let v = twist::<Ee, Tool, Base, ToolAxes>().erase();
    let r_tool_world = orient::<World, ToolAxes>().erase();
    assert_eq!(fails(v.express_in(&r_tool_world)), (RuleId::T5, "T5Basis"));
}

#[test]
fn t5_transform_wrong_point() {
    let x_l1_l2 = pose::<L2, L1>().erase();
    let v = twist::<Wrist, Tool, Base, L2>().erase();
    assert_eq!(fails(v.transform_by(&x_l1_l2)), (RuleId::T5, "T5Point"));
    let v = twist::<L2, Tool, Base, ToolAxes>().erase();
    assert_eq!(fails(v.transform_by(&x_l1_l2)), (RuleId::T5, "T5Basis"));
}

#[test]
fn t6_rebase_without_proof() {
    let v = twist::<Ee, Tool, Link1, World>().erase();
    let base_on_cart = rigid::<Base, Cart>().erase();
    assert_eq!(fails(v.rebase_rigid(&base_on_cart)), (RuleId::T6, "T6Wrt"));
    assert_eq!(fails(v.rebody_rigid(&base_on_cart)), (RuleId::T6, "T6Of"));
    assert_eq!(
        fails(rigid::<Tool, Link1>().erase().then(&base_on_cart)),
        (RuleId::T6, "T6Chain")
    );
}

#[test]
fn t7_superpose_chain() {
    let v_link1_tool = twist::<Ee, Tool, Link1, World>().erase();
    let cases = [
        (twist::<Ee, Link1, Base, World>().erase(), "T7Body"),
        (twist::<Ee, Tool, Base, World>().erase(), "T7RefBody"),
        (twist::<Wrist, Tool, Link1, World>().erase(), "T7Point"),
        (twist::<Ee, Tool, Link1, ToolAxes>().erase(), "T7Basis"),
    ];
    for (rhs, check) in cases {
        assert_eq!(fails(v_link1_tool.try_add(&rhs)), (RuleId::T7, check));
    }
}

#[test]
fn t8_cross_products() {
    let v = twist::<Ee, Link1, Base, World>().erase();
    assert_eq!(
        fails(v.cross_motion(&twist::<Wrist, Tool, Link1, World>().erase())),
        (RuleId::T8, "T8Point")
    );
    assert_eq!(
        fails(v.cross_motion(&twist::<Ee, Tool, Link1, ToolAxes>().erase())),
        (RuleId::T8, "T8Basis")
    );
    let momentum = |at_wrist: bool| {
        let i = inertia::<Tool, Ee, World>().erase();
        if at_wrist {
            let i = i.change_point(&pos::<Wrist, Ee, World>().erase()).unwrap();
            i.momentum(&twist::<Wrist, Tool, Cart, World>().erase())
                .unwrap()
        } else {
            i.momentum(&twist::<Ee, Tool, Cart, World>().erase())
                .unwrap()
        }
    };
    assert_eq!(
        fails(v.cross_force(&momentum(true))),
        (RuleId::T8, "T8Point")
    );
    assert_eq!(
        fails(v.cross_force(&momentum(false))),
        (RuleId::T8, "T8Body")
    );
    let own = inertia::<Link1, Ee, World>().erase();
    let h_cart = own
        .momentum(&twist::<Ee, Link1, Cart, World>().erase())
        .unwrap();
    assert_eq!(fails(v.cross_force(&h_cart)), (RuleId::T8, "T8RefBody"));
}

#[test]
fn a1_compose_moving() {
    let a_base_link1 = accel::<Ee, Link1, Base, World, Spatial>().erase();
    let v_base_link1 = twist::<Ee, Link1, Base, World>().erase();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>().erase();
    let cases = [
        (
            accel::<Wrist, Tool, Link1, World, Spatial>().erase(),
            "A1Point",
        ),
        (accel::<Ee, Tool, Cart, World, Spatial>().erase(), "A1Chain"),
        (
            accel::<Ee, Tool, Link1, ToolAxes, Spatial>().erase(),
            "A1Basis",
        ),
    ];
    for (a, check) in cases {
        assert_eq!(
            fails(a_base_link1.compose_moving(&v_base_link1, &a, &v_link1_tool)),
            (RuleId::A1, check)
        );
    }
    // The twists must be those of the composed motions (a parameter type in the typed API).
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>().erase();
    assert_eq!(
        fails(a_base_link1.compose_moving(&v_link1_tool, &a_link1_tool, &v_link1_tool)),
        (RuleId::A1, "A1Motion")
    );
    assert_eq!(
        fails(v_base_link1.cross_motion(&twist::<Ee, Tool, Cart, World>().erase())),
        (RuleId::A1, "A1Chain")
    );
}

#[test]
fn a3_classical_compose() {
    let a_classical = accel::<Ee, Link1, Base, World, Classical>().erase();
    let v_base_link1 = twist::<Ee, Link1, Base, World>().erase();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>().erase();
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>().erase();
    assert_eq!(
        fails(a_classical.compose_moving(&v_base_link1, &a_link1_tool, &v_link1_tool)),
        (RuleId::A3, "A3Kind")
    );
    assert_eq!(
        fails(a_classical.change_point(&pos::<Wrist, Ee, World>().erase())),
        (RuleId::A3, "A3Kind")
    );
    let spatial = accel::<Ee, Link1, Base, World, Spatial>().erase();
    assert_eq!(fails(spatial.try_add(&a_classical)), (RuleId::A3, "A3Kind"));
    // Conversions need the twist of the same motion.
    assert_eq!(
        fails(spatial.to_classical(&v_link1_tool)),
        (RuleId::A3, "A3Motion")
    );
    assert!(spatial.to_classical(&v_base_link1).is_ok());
}

#[test]
fn f1_superpose_wrenches() {
    let w = wrench::<Ee, Tool, Net, World>().erase();
    let cases = [
        (wrench::<Wrist, Tool, Net, World>().erase(), "F1Point"),
        (wrench::<Ee, Link1, Net, World>().erase(), "F1Body"),
        (wrench::<Ee, Tool, Base, World>().erase(), "F1Source"),
        (wrench::<Ee, Tool, Net, ToolAxes>().erase(), "F1Basis"),
    ];
    for (rhs, check) in cases {
        assert_eq!(fails(w.try_add(&rhs)), (RuleId::F1, check));
    }
}

#[test]
fn f2_change_point() {
    let w = wrench::<Ee, Tool, Net, World>().erase();
    assert_eq!(
        fails(w.change_point(&pos::<Elbow, Wrist, World>().erase())),
        (RuleId::F2, "F2Point")
    );
    assert_eq!(
        fails(w.change_point(&pos::<Wrist, Ee, ToolAxes>().erase())),
        (RuleId::F2, "F2Basis")
    );
}

#[test]
fn f3_transform() {
    let x_l1_l2 = pose::<L2, L1>().erase();
    assert_eq!(
        fails(wrench::<Ee, Tool, Net, L2>().erase().transform_by(&x_l1_l2)),
        (RuleId::F3, "F3Point")
    );
    assert_eq!(
        fails(
            wrench::<L2, Tool, Net, World>()
                .erase()
                .transform_by(&x_l1_l2)
        ),
        (RuleId::F3, "F3Basis")
    );
    assert_eq!(
        fails(
            wrench::<Ee, Tool, Net, ToolAxes>()
                .erase()
                .express_in(&orient::<World, ToolAxes>().erase())
        ),
        (RuleId::F3, "F3Basis")
    );
}

#[test]
fn f4_power() {
    let v = twist::<Ee, Tool, World, World>().erase();
    let cases = [
        (wrench::<Wrist, Tool, Net, World>().erase(), "F4Point"),
        (wrench::<Ee, Tool, Net, ToolAxes>().erase(), "F4Basis"),
        (wrench::<Ee, Link1, Net, World>().erase(), "F4Body"),
    ];
    for (w, check) in cases {
        assert_eq!(fails(v.dot(&w)), (RuleId::F4, check));
        assert_eq!(fails(v.power(&w)), (RuleId::F4, check));
    }
    let moving = twist::<Ee, Tool, Link1, World>().erase();
    let w = wrench::<Ee, Tool, Net, World>().erase();
    assert_eq!(fails(moving.power(&w)), (RuleId::F4, "F4Inertial"));
    assert!(moving.dot(&w).is_ok());
}

#[test]
fn f5_reaction_of_net() {
    let w = wrench::<Ee, Tool, Net, World>().erase();
    assert_eq!(fails(w.reaction()), (RuleId::F5, "F5Body"));
    assert!(
        wrench::<Ee, Tool, Link1, World>()
            .erase()
            .reaction()
            .is_ok()
    );
}

#[test]
fn i1_newton_euler() {
    let i = inertia::<Tool, Ee, World>().erase();
    let a = accel::<Ee, Tool, World, World, Spatial>().erase();
    let twists = [
        (twist::<Wrist, Tool, World, World>().erase(), "I1Point"),
        (twist::<Ee, Link1, World, World>().erase(), "I1Body"),
        (twist::<Ee, Tool, World, ToolAxes>().erase(), "I1Basis"),
    ];
    for (v, check) in twists {
        assert_eq!(fails(i.newton_euler(&v, &a)), (RuleId::I1, check));
    }
    let v_link1 = twist::<Ee, Tool, Link1, World>().erase();
    let a_link1 = accel::<Ee, Tool, Link1, World, Spatial>().erase();
    assert_eq!(
        fails(i.newton_euler(&v_link1, &a_link1)),
        (RuleId::I1, "I1Inertial")
    );
    let v = twist::<Ee, Tool, World, World>().erase();
    let a_cart = accel::<Ee, Tool, Cart, World, Spatial>().erase();
    assert_eq!(
        fails(i.newton_euler(&v, &a_cart)),
        (RuleId::I1, "I1RefBody")
    );
    let classical = accel::<Ee, Tool, World, World, Classical>().erase();
    assert_eq!(
        fails(i.newton_euler(&v, &classical)),
        (RuleId::A3, "A3Kind")
    );
    assert!(i.newton_euler(&v, &a).is_ok());
}

#[test]
fn i2_inertia() {
    let i = inertia::<Tool, Ee, World>().erase();
    assert_eq!(
        fails(i.change_point(&pos::<Elbow, Wrist, World>().erase())),
        (RuleId::I2, "I2Point")
    );
    assert_eq!(
        fails(i.change_point(&pos::<Wrist, Ee, ToolAxes>().erase())),
        (RuleId::I2, "I2Basis")
    );
    let cases = [
        (inertia::<Link1, Ee, World>().erase(), "I2SumBody"),
        (inertia::<Tool, Wrist, World>().erase(), "I2SumPoint"),
        (inertia::<Tool, Ee, ToolAxes>().erase(), "I2SumBasis"),
    ];
    for (rhs, check) in cases {
        assert_eq!(fails(i.try_add(&rhs)), (RuleId::I2, check));
    }
    assert_eq!(
        fails(i.lump_into(&rigid::<Link1, Base>().erase())),
        (RuleId::I2, "I2Rigid")
    );
}

/// G3 has no compile-fail case (it is the boundary itself): a checked value enters the
/// typed world only with its own tags.
#[test]
fn g3_boundary() {
    let v = twist::<Ee, Tool, Link1, World>().erase();
    assert!(v.try_typed::<Ee, Tool, Link1, World>().is_ok());
    let err = v.try_typed::<Ee, Tool, Base, World>().unwrap_err();
    assert_eq!(err.rule(), RuleId::G3);
    assert_eq!(
        err.to_string(),
        "G3: cannot type Twist(ee|tool, link1, [world]) as Twist(ee|tool, base, [world]): \
         the value's tags are not the requested type's tags"
    );
    let r = rigid::<Tool, Link1>().erase();
    assert!(r.try_typed::<Tool, Link1>().is_ok());
    assert_eq!(r.try_typed::<Link1, Tool>().unwrap_err().rule(), RuleId::G3);
}

#[test]
fn t2_seed_missing_change_point() {
    let v_prev = twist::<Joint1, Body1, World, Root1>().erase();
    let a_prev = accel::<Joint1, Body1, World, Root1, Spatial>().erase();
    let r_prev = orient::<Root1, Root2>().erase();
    let v_joint = twist::<Joint2, Body2, Body1, Root2>().erase();
    let a_joint = accel::<Joint2, Body2, Body1, Root2, Spatial>().erase();
    let v_cc = v_prev.express_in(&r_prev).unwrap();
    assert_eq!(fails(v_cc.compose(&v_joint)), (RuleId::T2, "T2Point"));
    let a_cc = a_prev.express_in(&r_prev).unwrap();
    let v_ed = twist::<Joint1, Body1, World, Root2>().erase();
    let v_dc = twist::<Joint1, Body2, Body1, Root2>().erase();
    assert_eq!(
        fails(a_cc.compose_moving(&v_ed, &a_joint, &v_dc)),
        (RuleId::A1, "A1Point")
    );
}

#[test]
fn t2_seed_missing_change_coordinates() {
    let v_prev = twist::<Joint1, Body1, World, Root1>().erase();
    let a_prev = accel::<Joint1, Body1, World, Root1, Spatial>().erase();
    let p_joint = pos::<Joint2, Joint1, Root1>().erase();
    let v_joint = twist::<Joint2, Body2, Body1, Root2>().erase();
    let a_joint = accel::<Joint2, Body2, Body1, Root2, Spatial>().erase();
    let v_cp = v_prev.change_point(&p_joint).unwrap();
    assert_eq!(fails(v_cp.compose(&v_joint)), (RuleId::T2, "T2Basis"));
    let a_cp = a_prev.change_point(&p_joint).unwrap();
    let v_dc = twist::<Joint2, Body2, Body1, Root1>().erase();
    assert_eq!(
        fails(a_cp.compose_moving(&v_cp, &a_joint, &v_dc)),
        (RuleId::A1, "A1Basis")
    );
}

#[test]
fn a1_compose_moving_wrong_twists() {
    let a_base_link1 = accel::<Ee, Link1, Base, World, Spatial>().erase();
    let a_link1_tool = accel::<Ee, Tool, Link1, World, Spatial>().erase();
    let v_base_link1 = twist::<Ee, Link1, Base, World>().erase();
    let v_link1_tool = twist::<Ee, Tool, Link1, World>().erase();
    assert_eq!(
        fails(a_base_link1.compose_moving(&v_link1_tool, &a_link1_tool, &v_base_link1)),
        (RuleId::A1, "A1Motion")
    );
    assert_eq!(
        fails(a_base_link1.compose_moving(
            &twist::<Wrist, Link1, Base, World>().erase(),
            &a_link1_tool,
            &v_link1_tool,
        )),
        (RuleId::A1, "A1Motion")
    );
}

#[test]
fn a3_conversion_wrong_velocity() {
    let a = accel::<Ee, Tool, Base, World, Spatial>().erase();
    assert_eq!(
        fails(a.to_classical(&twist::<Ee, Link1, Base, World>().erase())),
        (RuleId::A3, "A3Motion")
    );
    let classical = accel::<Ee, Tool, Base, World, Classical>().erase();
    assert_eq!(
        fails(classical.to_spatial(&twist::<Ee, Tool, Cart, World>().erase())),
        (RuleId::A3, "A3Motion")
    );
    assert_eq!(
        fails(classical.change_point_with(
            &pos::<Wrist, Ee, World>().erase(),
            &angular_velocity::<Link1, Base, World>().erase(),
        )),
        (RuleId::A3, "A3Motion")
    );
}

#[test]
fn f1_resultants_do_not_superpose() {
    let net = wrench::<Ee, Tool, Net, World>().erase();
    assert_eq!(fails(net.try_add(&net)), (RuleId::F1, "F1Contribution"));
    assert_eq!(fails(net.into_partial()), (RuleId::F1, "F1Contribution"));
    let partial = wrench::<Ee, Tool, Base, World>()
        .erase()
        .into_partial()
        .expect("a body's wrench is a contribution");
    assert_eq!(fails(net.try_add(&partial)), (RuleId::F1, "F1Source"));
    assert!(partial.try_add(&partial).is_ok());
}

#[test]
fn g4_world_name() {
    // At runtime "world" is World: a body of that name is refused, the point and the
    // basis are World's own.
    let mut names = semdyn::checked::Names::new();
    assert!(names.body("world").is_err());
    assert_eq!(names.point("world"), Ok(names.world_point()));
    assert_eq!(names.basis("world"), Ok(names.world_basis()));
    // A model whose moving link is named "world" is refused when it is built.
    let err = semdyn::formats::urdf::read(
        r#"<robot name="r"><link name="base"/><link name="world"/>
           <joint name="j" type="continuous"><parent link="base"/><child link="world"/></joint></robot>"#,
    )
    .unwrap_err();
    assert!(err.to_string().contains("G4"), "{err}");
}

#[test]
fn g4_declared_by_hand() {
    // The checked twin's assertion of an inertial body is `unsafe`, and a name already
    // moving cannot be asserted inertial after the fact.
    let mut names = semdyn::checked::Names::new();
    let _ = names.body("cart").expect("a valid name");
    #[allow(unsafe_code)]
    // SAFETY: refused, so nothing is asserted.
    let refused = unsafe { names.assume_inertial_body("cart") };
    assert!(refused.is_err());
}

#[test]
fn g2_zero_of_two_bodies() {
    // The checked twin's one constructor from nothing is the identity pose of a frame
    // relative to itself; its tags say so.
    let frame = <ToolFrame as Frame>::TAG;
    let identity: semdyn::checked::DynPose = semdyn::checked::DynPose::identity(frame);
    assert_eq!(identity.tags().of, identity.tags().wrt);
    assert_eq!(*identity.as_coords(), PoseCoords::identity());
    // The typed zeros exist only for a thing relative to itself.
    assert_eq!(
        Twist::<Ee, Tool, Tool, World>::zero().erase().tags().of,
        <Tool as Body>::TAG
    );
}
