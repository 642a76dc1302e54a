//! What the checked twin says: one snapshot of every kind of `SemanticError` message,
//! with runtime names from a `Names` registry.

use nalgebra::Vector3;
use semdyn::checked::{
    DynAcceleration, DynInertia, DynPosition, DynTwist, DynWrench, Names, SemanticError,
};
use semdyn::semantics::{
    AccelKindId, AccelerationTags, ForceCoords, InertiaCoords, InertiaTags, MotionCoords,
    MotionTags, PositionTags, SourceId, WrenchTags,
};

fn messages() -> Result<Vec<String>, Box<dyn std::error::Error>> {
    let mut n = Names::new();
    let (ee, wrist) = (n.point("ee")?, n.point("wrist")?);
    let (tool, link1, base) = (n.body("tool")?, n.body("link1")?, n.body("base")?);
    let (world, tool_axes) = (n.world_basis(), n.basis("tool_axes")?);
    let motion = |at, of, wrt, basis| MotionTags { at, of, wrt, basis };
    let twist = |t| DynTwist::<f64>::assume_from_raw(t, MotionCoords::zero());
    let mut out = Vec::new();
    let mut push = |e: SemanticError| out.push(e.to_string());

    // Mismatch, P4 (reversed order), NotInertial, NoReaction, WrongKind, WrongOperand, Boundary.
    let v_base_link1 = twist(motion(wrist, link1, base, world));
    let v_link1_tool = twist(motion(ee, tool, link1, world));
    push(v_base_link1.compose(&v_link1_tool).unwrap_err());
    push(
        twist(motion(ee, link1, base, world))
            .compose(&twist(motion(ee, tool, link1, tool_axes)))
            .unwrap_err(),
    );
    push(
        v_link1_tool
            .compose(&twist(motion(ee, link1, base, world)))
            .unwrap_err(),
    );
    let p = DynPosition::<f64>::assume_from_raw(
        PositionTags {
            of: ee,
            wrt: ee,
            basis: tool_axes,
        },
        Vector3::zeros(),
    );
    push(v_link1_tool.change_point(&p).unwrap_err());
    let w = DynWrench::<f64>::assume_from_raw(
        WrenchTags {
            at: ee,
            on: tool,
            by: SourceId::NET,
            basis: world,
        },
        ForceCoords::zero(),
    );
    push(v_link1_tool.power(&w).unwrap_err());
    push(w.reaction().unwrap_err());
    let classical = DynAcceleration::<f64>::assume_from_raw(
        AccelerationTags {
            motion: motion(ee, tool, link1, world),
            kind: AccelKindId::Classical,
        },
        MotionCoords::zero(),
    );
    push(classical.change_point(&p).unwrap_err());
    let spatial = DynAcceleration::<f64>::assume_from_raw(
        AccelerationTags {
            motion: motion(ee, tool, link1, world),
            kind: AccelKindId::Spatial,
        },
        MotionCoords::zero(),
    );
    push(spatial.to_classical(&v_base_link1).unwrap_err());
    let i = DynInertia::<f64>::assume_from_raw(
        InertiaTags {
            of: tool,
            about: ee,
            basis: world,
        },
        InertiaCoords::zero(),
    );
    push(i.newton_euler(&v_link1_tool, &spatial).unwrap_err());
    push(v_link1_tool.try_typed::<semdyn::semantics::World, semdyn::semantics::World, semdyn::semantics::World, semdyn::semantics::World>().unwrap_err());
    Ok(out)
}

#[test]
fn every_kind_of_error_message() -> Result<(), Box<dyn std::error::Error>> {
    let messages = messages()?;
    assert_eq!(messages.len(), 10);
    insta::assert_snapshot!(messages.join("\n"));
    Ok(())
}
