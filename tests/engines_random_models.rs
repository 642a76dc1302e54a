//! Property: on randomly generated trees and chains (random joint types, skewed axes,
//! rotated origins, random valid inertias), the typed, KDL-style (chains) and
//! Featherstone-style engines agree to 1e-12 and satisfy the identities.

use nalgebra::{Matrix3, Rotation3, Vector3};
use proptest::prelude::*;
use semdyn::conventions::featherstone::FeatherstoneEngine;
use semdyn::conventions::kdl::KdlEngine;
use semdyn::dynamics::check::{StateBounds, cross_check};
use semdyn::dynamics::{DynamicsEngine, TypedEngine};
use semdyn::formats::common::authored_inertial;
use semdyn::model::rotation::assume_pose;
use semdyn::model::{JointKind, JointSpec, LinkSource, Model, ModelBuilder};

#[derive(Debug, Clone)]
struct LinkGen {
    parent: usize, // index into the links made so far (0 = base)
    kind: u8,      // 0 revolute, 1 continuous, 2 prismatic, 3 fixed
    axis: [f64; 3],
    xyz: [f64; 3],
    rpy: [f64; 3],
    mass: f64,
    com: [f64; 3],
    principal: [f64; 3],
    axes_rpy: [f64; 3],
}

fn link_gen(max_parent: usize) -> impl Strategy<Value = LinkGen> {
    let v = || prop::array::uniform3(-0.5f64..0.5);
    (
        0..=max_parent,
        0u8..4,
        prop::array::uniform3(-1.0f64..1.0),
        v(),
        prop::array::uniform3(-3.0f64..3.0),
        0.1f64..5.0,
        v(),
        prop::array::uniform3(0.01f64..1.0),
        prop::array::uniform3(-3.0f64..3.0),
    )
        .prop_map(
            |(parent, kind, axis, xyz, rpy, mass, com, principal, axes_rpy)| LinkGen {
                parent,
                kind,
                axis,
                xyz,
                rpy,
                mass,
                com,
                principal,
                axes_rpy,
            },
        )
}

fn build(links: &[LinkGen], chain: bool) -> Option<Model> {
    let mut b = ModelBuilder::new("random");
    b.link("base");
    for (k, l) in links.iter().enumerate() {
        let name = format!("l{}", k + 1);
        let parent = if chain || k == 0 {
            if k == 0 {
                "base".to_string()
            } else {
                format!("l{k}")
            }
        } else {
            let p = l.parent.min(k);
            if p == 0 {
                "base".to_string()
            } else {
                format!("l{p}")
            }
        };
        // Principal moments made to satisfy the triangle inequality.
        let [a, bb, c] = l.principal;
        let tensor = Matrix3::from_diagonal(&Vector3::new(a + bb, bb + c, a + c)) * (l.mass * 0.01);
        let inertia = authored_inertial(
            l.mass,
            &Vector3::from(l.com),
            &semdyn::model::rotation::from_rpy(l.axes_rpy),
            &tensor,
        );
        b.link_with(&name, inertia, LinkSource::default());
        let kind = match l.kind {
            0 => JointKind::Revolute,
            1 => JointKind::Continuous,
            2 => JointKind::Prismatic,
            _ => JointKind::Fixed,
        };
        let axis = Vector3::from(l.axis);
        if axis.norm() < 0.1 {
            return None;
        }
        b.joint(
            JointSpec::new(&format!("j{}", k + 1), kind, &parent, &name)
                .origin(assume_pose(
                    Vector3::from(l.xyz),
                    Rotation3::from_euler_angles(l.rpy[0], l.rpy[1], l.rpy[2]),
                ))
                .axis(axis),
        );
    }
    b.build().ok().filter(|m| m.dof() > 0)
}

fn agree(model: &Model, seed: u64) -> Result<(), String> {
    let typed = TypedEngine::new(model);
    let fs = FeatherstoneEngine::new(model).map_err(|e| e.to_string())?;
    let kdl = KdlEngine::new(model);
    let mut engines: Vec<&dyn DynamicsEngine> = vec![&typed, &fs];
    if let Ok(k) = &kdl {
        engines.push(k);
    } else if model.is_chain() {
        return Err("KDL refused a chain".to_string());
    }
    let r = cross_check(model, &engines, 20, seed, &StateBounds::default(), |_| {});
    match r.rows.iter().find(|row| !row.agrees()) {
        None => Ok(()),
        Some(row) => Err(format!(
            "{} / {}: {:.3e} at joint {}",
            row.quantity,
            row.engine,
            row.max_rel,
            row.joint + 1
        )),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    #[test]
    fn engines_agree_on_random_chains(links in prop::collection::vec(link_gen(0), 1..7), seed in 0u64..1000) {
        if let Some(model) = build(&links, true) {
            prop_assert!(agree(&model, seed).is_ok(), "{:?}", agree(&model, seed));
        }
    }

    #[test]
    fn engines_agree_on_random_trees(links in prop::collection::vec(link_gen(6), 2..8), seed in 0u64..1000) {
        if let Some(model) = build(&links, false) {
            prop_assert!(agree(&model, seed).is_ok(), "{:?}", agree(&model, seed));
        }
    }
}
