//! Two models of one robot compared link by link, in a pose where both are the same
//! robot in the same place (the lint's [`Reference`]): each link's mass and CoM in the
//! root frame, and, where they differ, the mistake the difference looks like.
//!
//! Beyond the catalogue's edits of one link (a CoM in millimetres, a sign, grams), two
//! readings only a second model can show: the CoM's numbers are the other model's
//! numbers in the other model's link frame, copied without the frame change
//! ([`Kind::ComInWrongFrame`], youbot/youbot-ros-pkg#24), and one CoM coordinate
//! differs while the other two agree ([`Kind::ComMistyped`]).

use nalgebra::Vector3;

use super::Kind;
use super::catalogue::{Edit, Form, Parameter, apply, hypotheses, p as number, text};
use crate::model::lint::Reference;
use crate::model::statics::link_pose;
use crate::model::{DynamicsView, Model};

/// One link's mass and CoM against the reference's.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkComparison {
    /// The link (in the diagnosed model).
    pub link: String,
    /// The paired link of the reference.
    pub reference_link: String,
    /// Masses (kg): the model's, the reference's.
    pub mass: [f64; 2],
    /// CoM in the root frame at the common pose (m): the model's, the reference's.
    pub com: [Vector3<f64>; 2],
    /// Their distance (m).
    pub distance: f64,
    /// The mistake the difference looks like, when one fits.
    pub explanation: Option<LinkExplanation>,
}

/// The mistake behind one link's difference.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkExplanation {
    /// The kind.
    pub kind: Kind,
    /// Its parameters.
    pub parameters: Vec<Parameter>,
    /// The CoM distance once it is undone (m).
    pub distance_after: f64,
    /// The CoM the model should have, in its link frame (m).
    pub com_fixed: Vector3<f64>,
}

type Reading = (
    f64,
    Option<Vector3<f64>>,
    Option<Vector3<f64>>,
    nalgebra::Isometry3<f64>,
);

/// Mass, CoM in the root frame, CoM in the link frame and the link's pose in the root
/// frame, at `q`.
fn reading(m: &Model, q: &[f64], link: &str) -> Option<Reading> {
    let id = m.link_id(link)?;
    let x = link_pose(&DynamicsView::new(m), q, id).ok()?;
    let c = m.link(id).inertial().effective();
    let iso = nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::from(x.translation),
        nalgebra::UnitQuaternion::from_rotation_matrix(&x.rotation),
    );
    let local = c.com();
    Some((c.mass, local.map(|com| x.transform_point(&com)), local, iso))
}

/// Every paired link whose CoM is more than `pairing.tolerance` away from the
/// reference's, or whose mass is more than 10 % off, with the mistake it looks like.
pub fn compare_links(model: &Model, pairing: &Reference) -> Vec<LinkComparison> {
    let mut out = Vec::new();
    let tol = pairing.tolerance;
    for (ours, theirs) in &pairing.links {
        let (Some(a), Some(b)) = (
            reading(model, &pairing.q_model, ours),
            reading(&pairing.model, &pairing.q_reference, theirs),
        ) else {
            continue;
        };
        let ((m1, Some(c1), Some(l1), x1), (m2, Some(c2), Some(l2), _)) = (a, b) else {
            continue;
        };
        let distance = (c1 - c2).norm();
        let mass_off = (m1 - m2).abs() > 0.1 * m1.abs().max(m2.abs());
        if distance <= tol && !mass_off {
            continue;
        }
        // The reference's CoM in our link frame: what the model should say.
        let fixed = x1
            .inverse_transform_point(&nalgebra::Point3::from(c2))
            .coords;
        let mut explanation = None;
        if distance > tol {
            explanation = catalogued(model, pairing, ours, &c2, tol).or_else(|| {
                let copied = (l1 - l2).norm();
                if copied <= 0.3 * distance {
                    return Some(LinkExplanation {
                        kind: Kind::ComInWrongFrame,
                        parameters: vec![
                            text("frame", &format!("{theirs} of the reference")),
                            number("numbers_apart", copied),
                        ],
                        distance_after: copied,
                        com_fixed: fixed,
                    });
                }
                // One coordinate off, the other two agreeing, in either frame.
                for (frame, expected) in [("reference", l2), ("link", fixed)] {
                    let d = l1 - expected;
                    let off: Vec<usize> = (0..3).filter(|&k| d[k].abs() > 0.003).collect();
                    if let [k] = off[..]
                        && (0..3).filter(|&i| i != k).all(|i| d[i].abs() <= 0.002)
                    {
                        let mut rest = d;
                        rest[k] = 0.0;
                        let mut c = l1;
                        c[k] = expected[k];
                        return Some(LinkExplanation {
                            kind: Kind::ComMistyped,
                            parameters: vec![
                                text("component", ["x", "y", "z"][k]),
                                number("value", l1[k]),
                                number("expected", expected[k]),
                                text("frame", frame),
                            ],
                            distance_after: rest.norm(),
                            com_fixed: if frame == "link" { c } else { fixed },
                        });
                    }
                }
                None
            });
        } else if (m1 / m2 - 1000.0).abs() < 1.0 || (m2 / m1 - 1000.0).abs() < 1.0 {
            explanation = Some(LinkExplanation {
                kind: Kind::MassInGrams,
                parameters: vec![number("scale", m2 / m1)],
                distance_after: distance,
                com_fixed: fixed,
            });
        }
        out.push(LinkComparison {
            link: ours.clone(),
            reference_link: theirs.clone(),
            mass: [m1, m2],
            com: [c1, c2],
            distance,
            explanation,
        });
    }
    out
}

/// A catalogued edit of the link alone that puts its CoM within `tol` of `target`.
fn catalogued(
    model: &Model,
    pairing: &Reference,
    link: &str,
    target: &Vector3<f64>,
    tol: f64,
) -> Option<LinkExplanation> {
    let id = model.link_id(link)?;
    let mut best: Option<LinkExplanation> = None;
    for h in hypotheses(model) {
        let Form::Exact(edits) = &h.form else {
            continue;
        };
        let only_this = edits
            .iter()
            .all(|e| matches!(e, Edit::SetInertial { link: l, .. } if *l == id));
        if !only_this || h.subject != [link] {
            continue;
        }
        let mut m = model.clone();
        apply(&mut m, &mut [], edits);
        let Some((_, Some(c), Some(local), _)) = reading(&m, &pairing.q_model, link) else {
            continue;
        };
        let d = (c - target).norm();
        // Within the tolerance and most of the way: a CoM scaled towards the link
        // origin is otherwise within a few millimetres of any nearby CoM.
        let before = reading(model, &pairing.q_model, link)
            .and_then(|r| r.1)
            .map_or(f64::INFINITY, |c0| (c0 - target).norm());
        if d <= tol && d <= 0.1 * before && best.as_ref().is_none_or(|b| d < b.distance_after) {
            best = Some(LinkExplanation {
                kind: h.kind,
                parameters: h.parameters.clone(),
                distance_after: d,
                com_fixed: local,
            });
        }
    }
    best
}

/// The pairing of two models of the same robot when nothing else is known: both at
/// `q = 0`, links paired by name, 5 mm.
pub fn by_name(model: &Model, reference: &Model) -> Reference {
    Reference {
        q_model: vec![0.0; model.dof()],
        q_reference: vec![0.0; reference.dof()],
        links: model
            .links()
            .iter()
            .filter(|l| reference.link_id(&l.name).is_some())
            .map(|l| (l.name.clone(), l.name.clone()))
            .collect(),
        tolerance: 0.005,
        description: format!("`{}`", reference.name),
        model: reference.clone(),
    }
}
