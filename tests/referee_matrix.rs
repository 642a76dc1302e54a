//! The referee scored: an independent engine (tests/support/independent.rs) making
//! each deliberate mistake on each serial shipped case, on a link and a joint chosen
//! from the model (the link with the largest first moment that has a child joint, the
//! second joint), refereed on the case's golden states with every quantity asked; the
//! finding scored against the mistake made and the matrix written to
//! `reports/referee.md`. Target: every mistake that changes the numbers named (its
//! kind and subject, or listed as indistinguishable on these states).

#[path = "support/independent.rs"]
mod independent;

use std::fmt::Write as _;

use independent::{Independent, Mistake, SERIAL};
use semdyn::diagnose::Kind;
use semdyn::testing::{BoundaryMistake, Finding, Referee, Report, corpus};

/// What the referee should say.
enum Expected {
    Kind(Kind, String),
    Boundary(&'static str),
}

fn leak(s: &str) -> &'static str {
    Box::leak(s.to_string().into_boxed_str())
}

/// The mistakes made on a case, with what should be found.
fn mistakes(name: &str) -> Vec<(String, Mistake, Expected)> {
    let model = corpus::case(name).unwrap().model().unwrap();
    let joints: Vec<String> = model.movable_joints().map(|j| j.name.clone()).collect();
    // The link with the largest first moment among those with a child joint.
    let link = model
        .links()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i > 0)
        .filter(|(i, _)| model.joints().iter().any(|j| j.parent == *i))
        .map(|(_, l)| {
            let e = l.inertial().effective();
            (e.mass * e.com().map_or(0.0, |c| c.norm()), l.name.clone())
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|x| x.1)
        .unwrap();
    let joint = joints[1.min(joints.len() - 1)].clone();
    let revolute = model.movable_joints().any(|j| j.kind().is_rotational());
    let (l, j) = (leak(&link), leak(&joint));
    let mut out = vec![
        (
            format!("CoM in the tip frame, `{l}`"),
            Mistake::TipFrameCom(l),
            Expected::Kind(Kind::ComInChildJointFrame, link.clone()),
        ),
        (
            format!("tensor about the origin, `{l}`"),
            Mistake::InertiaAboutOrigin(l),
            Expected::Kind(Kind::InertiaAboutOrigin, link.clone()),
        ),
        (
            format!("mass in grams, `{l}`"),
            Mistake::Grams(l),
            Expected::Kind(Kind::MassInGrams, link.clone()),
        ),
        (
            format!("axis flipped, `{j}`"),
            Mistake::FlippedAxis(j),
            Expected::Kind(Kind::JointAxisSignFlipped, joint.clone()),
        ),
        (
            "mass matrix, upper triangle".to_string(),
            Mistake::UpperTriangleOnly,
            Expected::Boundary("mass_matrix_triangle"),
        ),
        (
            "Jacobians in link axes".to_string(),
            Mistake::LocalJacobian,
            Expected::Boundary("jacobian_convention"),
        ),
    ];
    if joints.len() > 1 {
        out.push((
            "joints in reverse order".to_string(),
            Mistake::ReversedOrder,
            Expected::Boundary("joint_order"),
        ));
    }
    if revolute {
        out.push((
            "degrees for radians".to_string(),
            Mistake::Degrees,
            Expected::Boundary("angle_unit"),
        ));
    }
    if name.contains("youbot") {
        let c = *semdyn::youbot::angles::CandleOffsets::default().as_array();
        out.push((
            "youBot raw angles".to_string(),
            Mistake::RawAngles(c),
            Expected::Boundary("angle_zero"),
        ));
    }
    out
}

/// `named`, `indistinguishable`, `no effect`, or what was found instead.
fn score(r: &Report, expected: &Expected) -> String {
    if r.finding == Finding::Agrees {
        return "no effect".to_string();
    }
    match (expected, &r.finding) {
        (Expected::Boundary(id), Finding::Boundary(b)) if b.mistake.id() == *id => {
            "named".to_string()
        }
        (Expected::Kind(k, s), Finding::Model { diagnosis, .. }) => {
            let c = &diagnosis.causes[0];
            if c.kind == *k && c.subject == [s.clone()] {
                "named".to_string()
            } else if c
                .indistinguishable_from
                .iter()
                .any(|a| a.kind == *k && a.subject == [s.clone()])
            {
                "indistinguishable".to_string()
            } else {
                format!("other: {} on {}", c.kind.id(), c.subject.join(", "))
            }
        }
        (_, Finding::Boundary(b)) => format!("other: {}", b.mistake.id()),
        (_, Finding::Kinematic(k)) => format!("other: {}", k.kind.id()),
        (_, Finding::Unexplained { .. }) => "unexplained".to_string(),
        (_, f) => format!("other: {f:?}").chars().take(60).collect(),
    }
}

#[test]
fn every_mistake_on_every_case_is_named() {
    let mut table = String::new();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut wrong = Vec::new();
    for name in SERIAL {
        let case = corpus::case(name).unwrap();
        let referee = Referee::case(name).unwrap();
        for (what, mistake, expected) in mistakes(name) {
            let mut e = Independent::new("independent", case.model_text, mistake);
            let r = referee.check(&mut e).unwrap();
            let s = score(&r, &expected);
            let found = match &r.finding {
                Finding::Boundary(b) => match &b.mistake {
                    BoundaryMistake::AngleZero { reading, .. } => {
                        format!("`angle_zero` ({reading:?})")
                    }
                    m => format!("`{}`", m.id()),
                },
                Finding::Model { diagnosis, .. } => {
                    let c = &diagnosis.causes[0];
                    format!("`{}` on {}", c.kind.id(), c.subject.join(", "))
                }
                Finding::Kinematic(k) => format!("`{}` on {}", k.kind.id(), k.subject.join(", ")),
                Finding::Agrees => "–".to_string(),
                _ => "–".to_string(),
            };
            let _ = writeln!(table, "| `{name}` | {what} | {found} | {s} |");
            let key = if s.starts_with("other") {
                "other"
            } else {
                s.as_str()
            };
            *counts.entry(key.to_string()).or_default() += 1;
            if !(s == "named" || s == "indistinguishable" || s == "no effect") {
                wrong.push(format!("{name}: {what}: {s}\n{r}"));
            }
        }
    }
    let total: usize = counts.values().sum();
    let summary: Vec<String> = counts.iter().map(|(k, v)| format!("{k} {v}")).collect();
    let report = format!(
        "# The referee, scored\n\n\
         Written by `cargo test --test referee_matrix`. An independent engine \
         (`tests/support/independent.rs`: urdf-rs and Newton–Euler in world \
         coordinates, none of semdyn's model or engines) makes each mistake on purpose \
         on each serial shipped case, on the link with the largest first moment that \
         has a child joint and on the second joint; the referee checks it on the \
         case's 20 golden states with τ, g, M, C·q̇, FD, every link's pose and \
         Jacobian asked, and its finding is scored against the mistake made.\n\n\
         {total} mistakes: {}.\n\n\
         | case | mistake | found | score |\n|---|---|---|---|\n{table}",
        summary.join(", ")
    );
    std::fs::write(
        concat!(env!("CARGO_MANIFEST_DIR"), "/reports/referee.md"),
        report,
    )
    .unwrap();
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
}
