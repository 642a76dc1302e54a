//! Naming the convention mistake behind a torque difference.
//!
//! [`diagnose`] takes a model and a reference (another model of the same robot, or a
//! [`StateTable`] of what another library or the real arm gave for some states) and
//! answers: do they [`agree`](Verdict::Agree) within the stated tolerance; or which
//! catalogued mistakes ([`catalogue`], [`Kind`]), on which link or joint and with which
//! fitted parameters, [`explain`](Verdict::Explained) the difference; or, when none
//! does, that it is [`unexplained`](Verdict::Unexplained), with the best partial
//! explanations and what each leaves.
//!
//! ```
//! use semdyn::diagnose::{Options, Reference, Verdict, Kind, diagnose};
//! use semdyn::formats::table::StateTable;
//! let model = semdyn::formats::read(
//!     concat!(env!("CARGO_MANIFEST_DIR"), "/models/synthetic/planar2.urdf").as_ref(), None)?;
//! // The other side's gravity torques for link2's mass read in grams.
//! let mut wrong = model.clone();
//! let link2 = model.link_id("link2").unwrap();
//! let i = model.link(link2).inertial().effective();
//! let grams = semdyn::semantics::InertiaCoords::from_com(1000.0 * i.mass, &i.com().unwrap(), &i.about_com());
//! wrong.assume_inertial(link2, semdyn::model::LinkInertial::Authored(grams));
//! let states = semdyn::diagnose::sample_states(&model, 8, 1, false);
//! let table = semdyn::diagnose::predict::table(&wrong, &states, false)?;
//! let d = diagnose(&model, &Reference::Table(table), &Options::default())?;
//! assert_eq!(d.verdict, Verdict::Explained);
//! assert_eq!(d.causes[0].kind, Kind::MassInGrams);
//! assert_eq!(d.causes[0].subject, ["link2"]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod catalogue;
pub mod fit;
pub mod pairing;
pub mod predict;
mod search;

pub use catalogue::{Hypothesis, Kind, Parameter, Value};

use crate::dynamics::StateError;
use crate::dynamics::check::{Sampler, StateBounds};
use crate::formats::table::{StateRow, StateTable, TableError};
use crate::model::Model;
use crate::model::lint::{LintOptions, Severity, lint};
use predict::{Quantities, Stack};
use search::{Base, Candidate, score};

/// How to diagnose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The largest difference (N·m, N, kg·m²) taken as agreement; `None`: 10⁻⁵ of the
    /// largest reference value, at least 10⁻⁵ (the reference's own rounding, a table
    /// printed with six digits, stays below it).
    pub tolerance: Option<f64>,
    /// Whether to search pairs (and longer walks) when no single mistake explains.
    pub pairs: bool,
    /// The most mistakes one explanation may have.
    pub max_causes: usize,
    /// How many of the best singles seed the pair search.
    pub beam: usize,
    /// States drawn for a model reference (half at rest, half moving).
    pub states: usize,
    /// Their seed.
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tolerance: None,
            pairs: true,
            max_causes: 4,
            beam: 8,
            states: 64,
            seed: 1,
        }
    }
}

/// What the other side is.
#[derive(Clone, Debug)]
pub enum Reference {
    /// Numbers for given states (τ, g and/or M), in the model's joint order
    /// ([`StateTable::in_order`]); coordinates of the model the table does not name
    /// are held at zero.
    Table(StateTable),
    /// Another model of the same robot: both are evaluated on drawn states, and the
    /// catalogue is applied to each against the other; links of the same name are
    /// compared at `q = 0` ([`pairing::by_name`]).
    Model(Model),
    /// Another model with the pose in which both are the same robot in the same place
    /// and the links to compare (the lint's reference, e.g.
    /// `youbot::reference::store_reference`'s): its joint angles are this model's less
    /// the model's pose plus the reference's, and the model's coordinates the
    /// reference lacks are held at zero.
    Paired(crate::model::lint::Reference),
}

/// The answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The largest difference is within the tolerance.
    Agree,
    /// Catalogued mistakes account for the difference (what is left is within the
    /// tolerance).
    Explained,
    /// No catalogued hypothesis accounts for it.
    Unexplained,
}

impl Verdict {
    /// The JSON name.
    pub const fn name(self) -> &'static str {
        match self {
            Verdict::Agree => "agree",
            Verdict::Explained => "explained",
            Verdict::Unexplained => "unexplained",
        }
    }
}

/// A difference per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointResidual {
    /// The joint (coordinate).
    pub joint: String,
    /// Largest absolute difference.
    pub max: f64,
    /// Root mean square.
    pub rms: f64,
}

/// A difference: largest, RMS, per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Residual {
    /// Largest absolute difference.
    pub max: f64,
    /// Root mean square over every entry.
    pub rms: f64,
    /// Per joint (τ and g of the joint, and its row of M).
    pub per_joint: Vec<JointResidual>,
}

impl Residual {
    fn of(r: &[f64], stack: &Stack, joints: &[String]) -> Residual {
        let rms = |s: f64, n: usize| if n == 0 { 0.0 } else { (s / n as f64).sqrt() };
        let mut per = vec![(0.0f64, 0.0f64, 0usize); joints.len()];
        for (x, &j) in r.iter().zip(&stack.joint) {
            let e = &mut per[j];
            e.0 = e.0.max(x.abs());
            e.1 += x * x;
            e.2 += 1;
        }
        Residual {
            max: r.iter().fold(0.0, |m, x| m.max(x.abs())),
            rms: rms(r.iter().map(|x| x * x).sum(), r.len()),
            per_joint: joints
                .iter()
                .zip(per)
                .map(|(j, (m, s, n))| JointResidual {
                    joint: j.clone(),
                    max: m,
                    rms: rms(s, n),
                })
                .collect(),
        }
    }
}

/// Which side a mistake is probably on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The diagnosed model: its lint flags the subject, and the hypothesis cures it.
    Model,
    /// The reference: the model is lint-clean on the subject and the hypothesis would
    /// make it implausible (or a reference model's lint flags it).
    Reference,
    /// The numbers cannot tell.
    Unknown,
}

impl Side {
    /// The JSON name.
    pub const fn name(self) -> &'static str {
        match self {
            Side::Model => "model",
            Side::Reference => "reference",
            Side::Unknown => "unknown",
        }
    }
}

/// Which model the hypothesis edits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AppliedTo {
    /// The diagnosed model, to reproduce the reference.
    Model,
    /// The reference model, to reproduce the diagnosed model.
    Reference,
}

/// A state that tells two hypotheses apart.
#[derive(Clone, Debug, PartialEq)]
pub struct Separation {
    /// Positions.
    pub q: Vec<f64>,
    /// Velocities.
    pub qd: Vec<f64>,
    /// Accelerations.
    pub qdd: Vec<f64>,
    /// The largest difference of the two predictions there.
    pub difference: f64,
    /// Whether only moving states separate them (they agree on every static probe).
    pub needs_motion: bool,
}

/// Another hypothesis that explains the difference as well on the given states.
#[derive(Clone, Debug, PartialEq)]
pub struct Alternative {
    /// Its kind.
    pub kind: Kind,
    /// Its subject.
    pub subject: Vec<String>,
    /// Its parameters.
    pub parameters: Vec<Parameter>,
    /// A state that separates it from the cause; `None` when no probe does.
    pub separated_by: Option<Separation>,
}

/// One ranked cause.
#[derive(Clone, Debug, PartialEq)]
pub struct Cause {
    /// The kind.
    pub kind: Kind,
    /// The links or joints (empty: the whole model).
    pub subject: Vec<String>,
    /// Parameters, fitted or exact.
    pub parameters: Vec<Parameter>,
    /// The difference before any hypothesis.
    pub residual_before: Residual,
    /// What is left after the explanation this cause belongs to.
    pub residual_after: Residual,
    /// What this cause alone leaves (the same as `residual_after` for a single).
    pub residual_alone: Option<Residual>,
    /// The explanation it belongs to (0 is the best; causes of one explanation share it).
    pub explanation: usize,
    /// Hypotheses it cannot be told apart from on the given states.
    pub indistinguishable_from: Vec<Alternative>,
    /// Which side the mistake is probably on.
    pub side: Side,
    /// Which model the hypothesis edits.
    pub applied_to: AppliedTo,
    /// The edited element in the model's own format (a URDF element, or the TOML
    /// tables of a KDL, Featherstone, store or DH model that name the subject): what
    /// the model would have to say to match the reference.
    pub fix: Option<String>,
}

/// A hypothesis without effect on the given states.
#[derive(Clone, Debug, PartialEq)]
pub struct NoEffect {
    /// The kind.
    pub kind: Kind,
    /// The subjects it was tried on.
    pub subjects: Vec<Vec<String>>,
}

/// One joint's difference per stacked entry, before and after the best explanation
/// (for the plots).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The joint.
    pub joint: String,
    /// Before.
    pub before: Vec<f64>,
    /// After.
    pub after: Vec<f64>,
}

/// The diagnosis.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnosis {
    /// The verdict.
    pub verdict: Verdict,
    /// The tolerance used.
    pub tolerance: f64,
    /// `max |model − reference|` over every entry.
    pub max_abs_difference: f64,
    /// The difference before any hypothesis.
    pub residual_before: Residual,
    /// The ranked causes.
    pub causes: Vec<Cause>,
    /// Hypotheses that change nothing on these states.
    pub no_effect: Vec<NoEffect>,
    /// The model's coordinates.
    pub joints: Vec<String>,
    /// How many states, and whether any moves.
    pub states: usize,
    /// Whether any state moves.
    pub moving: bool,
    /// The quantities compared (`tau`, `g`, `M`).
    pub quantities: Vec<&'static str>,
    /// The per-joint differences for the plots.
    pub series: Vec<Series>,
    /// How many hypotheses were scored.
    pub hypotheses: usize,
    /// For a model reference: the links whose mass or CoM differ from the reference's,
    /// each with the mistake it looks like.
    pub links: Vec<pairing::LinkComparison>,
    /// The diagnosed model with the best explanation applied, and the offsets of its
    /// coordinates (the table's angle plus the offset is the model's): a model that
    /// reproduces the reference. `None` unless explained.
    pub edited: Option<(Model, Vec<f64>)>,
}

/// Why a diagnosis could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DiagnoseError {
    /// The table does not fit the model.
    #[error(transparent)]
    Table(#[from] TableError),
    /// The table has neither τ, g nor M in every row.
    #[error("the table gives no `tau`, `g` or `M` in every row: nothing to compare")]
    NothingToCompare,
    /// A state the engines refuse.
    #[error(transparent)]
    State(#[from] StateError),
    /// The reference model has other coordinates.
    #[error("the reference has {found} coordinates, the model {expected}")]
    Coordinates {
        /// The model's.
        expected: usize,
        /// The reference's.
        found: usize,
    },
    /// No catalogued explanation reproduces the second table of
    /// [`diagnose_between`].
    #[error(
        "the second table is not explained by the catalogue: nothing to compare the first with"
    )]
    NotReproduced,
    /// The model's extra coordinates cannot be held.
    #[error(transparent)]
    Model(crate::model::ModelError),
    /// The model has no degree of freedom.
    #[error("the model has no degree of freedom: no joint torque to compare")]
    NoDegreesOfFreedom,
}

/// A progress report while the search runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// The stage (`singles`, `pairs`, `walk`).
    pub stage: &'static str,
    /// Done.
    pub done: usize,
    /// Of.
    pub total: usize,
}

/// `count` seeded states of `model` within its limits; the first half at rest, the
/// rest moving (all at rest when `static_only`).
pub fn sample_states(model: &Model, count: usize, seed: u64, static_only: bool) -> StateTable {
    let mut s = Sampler::new(seed);
    let bounds = StateBounds::default();
    let rows = (0..count)
        .map(|k| {
            let st = s.state(model, &bounds);
            let rest = static_only || k < count / 2;
            let n = st.q.len();
            StateRow {
                q: st.q,
                qd: if rest { vec![0.0; n] } else { st.qd },
                qdd: if rest { vec![0.0; n] } else { st.qdd },
                ..StateRow::default()
            }
        })
        .collect();
    StateTable {
        joints: model.movable_joints().map(|j| j.name.clone()).collect(),
        rows,
    }
}

fn coordinates(model: &Model) -> Vec<String> {
    model.movable_joints().map(|j| j.name.clone()).collect()
}

/// Diagnoses `model` against `reference`.
///
/// # Errors
/// [`DiagnoseError`] when the reference does not fit the model.
pub fn diagnose(
    model: &Model,
    reference: &Reference,
    options: &Options,
) -> Result<Diagnosis, DiagnoseError> {
    diagnose_with_progress(model, reference, options, &mut |_| {})
}

/// [`diagnose`], reporting progress.
///
/// # Errors
/// As [`diagnose`].
pub fn diagnose_with_progress(
    model: &Model,
    reference: &Reference,
    options: &Options,
    progress: &mut dyn FnMut(Progress),
) -> Result<Diagnosis, DiagnoseError> {
    if model.dof() == 0 {
        return Err(DiagnoseError::NoDegreesOfFreedom);
    }
    match reference {
        Reference::Table(t) => {
            // A table of some of the model's coordinates (an arm without its gripper's
            // fingers): the others are held at zero.
            let ours = coordinates(model);
            let missing: Vec<&str> = ours
                .iter()
                .filter(|j| !t.joints.is_empty() && !t.joints.contains(j))
                .map(String::as_str)
                .collect();
            let unknown = t.joints.iter().any(|j| !ours.contains(j));
            let base = if missing.is_empty() || unknown || missing.len() == ours.len() {
                model.clone()
            } else {
                model
                    .with_joints_fixed(&missing)
                    .map_err(DiagnoseError::Model)?
            };
            let t = t.in_order(&coordinates(&base))?;
            run(&base, &t, options, progress, AppliedTo::Model)
        }
        Reference::Model(other) => {
            if other.dof() != model.dof()
                && !names_cover(other, model)
                && !names_cover(model, other)
            {
                return Err(DiagnoseError::Coordinates {
                    expected: model.dof(),
                    found: other.dof(),
                });
            }
            let pairing = pairing::by_name(model, other);
            let mut d = paired(model, &pairing, options, progress)?;
            if d.verdict == Verdict::Unexplained && other.dof() == model.dof() {
                // The catalogue applied to the reference against the model's numbers.
                let states = sample_states(model, options.states, options.seed, false);
                let ours = predict::table(model, &states, false)?;
                let back = run(
                    other,
                    &renamed(&ours, &coordinates(other)),
                    options,
                    progress,
                    AppliedTo::Reference,
                )?;
                if back.verdict == Verdict::Explained {
                    let links = std::mem::take(&mut d.links);
                    d = back;
                    d.links = links;
                }
            }
            Ok(d)
        }
        Reference::Paired(pairing) => paired(model, pairing, options, progress),
    }
}

/// Whether every coordinate of `reference` is a coordinate of `model` by name.
fn names_cover(reference: &Model, model: &Model) -> bool {
    let ours = coordinates(model);
    coordinates(reference).iter().all(|j| ours.contains(j))
}

/// A model reference with its pairing: the links compared, then the torques on drawn
/// states with the angles mapped through the common pose.
fn paired(
    model: &Model,
    pairing: &crate::model::lint::Reference,
    options: &Options,
    progress: &mut dyn FnMut(Progress),
) -> Result<Diagnosis, DiagnoseError> {
    let links = pairing::compare_links(model, pairing);
    // The reference's coordinates the model lacks are held at zero too.
    let ours = coordinates(model);
    let extra: Vec<String> = coordinates(&pairing.model)
        .into_iter()
        .filter(|j| !ours.contains(j))
        .collect();
    let shares = coordinates(&pairing.model).iter().any(|j| ours.contains(j));
    let held_theirs: Vec<&str> = if shares {
        extra.iter().map(String::as_str).collect()
    } else {
        Vec::new()
    };
    let other = &pairing
        .model
        .with_joints_fixed(&held_theirs)
        .map_err(DiagnoseError::Model)?;
    let q_reference: Vec<f64> = coordinates(&pairing.model)
        .iter()
        .zip(&pairing.q_reference)
        .filter(|(j, _)| !held_theirs.contains(&j.as_str()))
        .map(|(_, q)| *q)
        .collect();
    let theirs = coordinates(other);
    // The model's coordinates the reference lacks are held at zero; with no name in
    // common the coordinates pair in order.
    let by_name = theirs.iter().all(|j| ours.contains(j));
    let (held, pairs): (Vec<&str>, Vec<(usize, usize)>) = if by_name {
        (
            ours.iter()
                .filter(|j| !theirs.contains(j))
                .map(String::as_str)
                .collect(),
            theirs
                .iter()
                .enumerate()
                .map(|(t, j)| (ours.iter().position(|o| o == j).unwrap_or(t), t))
                .collect(),
        )
    } else if ours.len() == theirs.len() {
        (Vec::new(), (0..ours.len()).map(|k| (k, k)).collect())
    } else {
        return Err(DiagnoseError::Coordinates {
            expected: ours.len(),
            found: theirs.len(),
        });
    };
    let base = model
        .with_joints_fixed(&held)
        .map_err(DiagnoseError::Model)?;
    let names = coordinates(&base);
    let states = sample_states(&base, options.states, options.seed, false);
    // The reference's angles: ours less our common pose plus theirs.
    let pose = |q: &[f64], k: usize| q.get(k).copied().unwrap_or(0.0);
    let mut mapped = StateTable {
        joints: theirs.clone(),
        rows: Vec::new(),
    };
    for r in &states.rows {
        let mut row = StateRow {
            q: vec![0.0; theirs.len()],
            qd: vec![0.0; theirs.len()],
            qdd: vec![0.0; theirs.len()],
            ..StateRow::default()
        };
        for &(o, t) in &pairs {
            let b = names.iter().position(|n| *n == ours[o]).unwrap_or(o);
            row.q[t] = r.q[b] - pose(&pairing.q_model, o) + pose(&q_reference, t);
            row.qd[t] = r.qd[b];
            row.qdd[t] = r.qdd[b];
        }
        mapped.rows.push(row);
    }
    let reference = predict::table(other, &mapped, false)?;
    // Back in our coordinates and angles.
    let mut table = states.clone();
    for (row, theirs_row) in table.rows.iter_mut().zip(&reference.rows) {
        let n = names.len();
        let (mut tau, mut g) = (vec![0.0; n], vec![0.0; n]);
        for &(o, t) in &pairs {
            let b = names.iter().position(|x| *x == ours[o]).unwrap_or(o);
            tau[b] = theirs_row.tau.as_ref().map_or(0.0, |v| v[t]);
            g[b] = theirs_row.g.as_ref().map_or(0.0, |v| v[t]);
        }
        row.tau = Some(tau);
        row.g = Some(g);
    }
    let mut d = run(&base, &table, options, progress, AppliedTo::Model)?;
    d.links = links;
    Ok(d)
}

/// Diagnoses two tables of the same model against each other: `first` against a
/// model that reproduces `second` (`model` itself when `second` agrees with it, else
/// `model` with `second`'s explanation applied). KDL's table against Pinocchio's for
/// one URDF is explained as the mistake that separates them.
///
/// # Errors
/// As [`diagnose`]; [`DiagnoseError::NotReproduced`] when no model reproduces
/// `second`.
pub fn diagnose_between(
    model: &Model,
    first: &StateTable,
    second: &StateTable,
    options: &Options,
) -> Result<Diagnosis, DiagnoseError> {
    let names = coordinates(model);
    let d2 = diagnose(model, &Reference::Table(second.clone()), options)?;
    let (base, offsets) = match (d2.verdict, d2.edited) {
        (Verdict::Agree, _) => (model.clone(), vec![0.0; names.len()]),
        (Verdict::Explained, Some(e)) => e,
        _ => return Err(DiagnoseError::NotReproduced),
    };
    // The base reads the table's angle plus its offsets.
    let first = predict::shifted(&first.in_order(&names)?, &offsets);
    diagnose(&base, &Reference::Table(first), options)
}

/// `t` with its joints renamed to `names` (the same order).
fn renamed(t: &StateTable, names: &[String]) -> StateTable {
    let mut t = t.clone();
    t.joints = names.to_vec();
    t
}

fn run(
    model: &Model,
    table: &StateTable,
    options: &Options,
    progress: &mut dyn FnMut(Progress),
    applied_to: AppliedTo,
) -> Result<Diagnosis, DiagnoseError> {
    let quantities = Quantities::of(table);
    if !(quantities.tau || quantities.g || quantities.m) {
        return Err(DiagnoseError::NothingToCompare);
    }
    let stack = Stack::new(table, quantities);
    let joints = table.joints.clone();
    let n = joints.len();
    let base = Base::new(
        model.clone(),
        vec![0.0; n],
        Vec::new(),
        table,
        quantities,
        &stack.values,
    )?;
    let start = base.candidate();
    // The scale of the torques: the smaller side's, so that a reference a thousand
    // times too large does not loosen the tolerance a thousandfold.
    let largest = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let scale = largest(&stack.values).min(largest(&base.prediction));
    let tolerance = options.tolerance.unwrap_or(1e-5 * scale.max(1.0));
    let before = Residual::of(&start.residual, &stack, &joints);
    let mut d = Diagnosis {
        verdict: Verdict::Agree,
        tolerance,
        max_abs_difference: start.max,
        residual_before: before.clone(),
        causes: Vec::new(),
        no_effect: Vec::new(),
        joints: joints.clone(),
        states: table.rows.len(),
        moving: table.moves(),
        quantities: quantities.names(),
        series: Vec::new(),
        hypotheses: 0,
        links: Vec::new(),
        edited: None,
    };
    let effect_floor = 1e-3 * tolerance;
    // Within the tolerance, and, under the default tolerance, either exact or
    // removing all but 1 % of the difference: a difference the states see in one
    // number (the first link's moment about a vertical axis) is otherwise matched
    // within the tolerance by whichever hypothesis changes that number about as much.
    let stated = options.tolerance.is_some();
    let explains = |c: &Candidate| {
        c.max <= tolerance && (stated || c.max <= 1e-3 * tolerance || c.max <= 0.01 * start.max)
    };
    if start.max <= tolerance {
        // What these states could not have shown.
        let singles = score(&base, effect_floor);
        d.hypotheses = singles.ranked.len() + singles.no_effect.len();
        d.no_effect = group_no_effect(&singles.no_effect);
        d.series = series(&start.residual, &start.residual, &stack, &joints);
        return Ok(d);
    }
    progress(Progress {
        stage: "singles",
        done: 0,
        total: 1,
    });
    let singles = score(&base, effect_floor);
    progress(Progress {
        stage: "singles",
        done: 1,
        total: 1,
    });
    d.hypotheses = singles.ranked.len() + singles.no_effect.len();
    d.no_effect = group_no_effect(&singles.no_effect);
    let rank = |a: &Candidate, b: &Candidate| {
        (a.steps.len(), a.fitted())
            .cmp(&(b.steps.len(), b.fitted()))
            .then(a.max.total_cmp(&b.max))
    };
    let mut partial: Vec<Candidate> = Vec::new();
    let mut explaining: Vec<Candidate> = singles
        .ranked
        .iter()
        .filter(|c| explains(c))
        .cloned()
        .collect();
    if explaining.is_empty() && options.pairs && options.max_causes >= 2 {
        let seeds: Vec<&Candidate> = singles
            .ranked
            .iter()
            .filter(|c| c.max < start.max)
            .take(options.beam)
            .collect();
        let mut best_pairs: Vec<Candidate> = Vec::new();
        for (k, seed) in seeds.iter().enumerate() {
            progress(Progress {
                stage: "pairs",
                done: k,
                total: seeds.len(),
            });
            let Ok(b) = Base::at(seed, table, quantities, &stack.values) else {
                continue;
            };
            let s = score(&b, effect_floor);
            d.hypotheses += s.ranked.len() + s.no_effect.len();
            for c in s.ranked.into_iter().take(4) {
                let dup = best_pairs.iter().any(|p| same_steps(p, &c));
                if !dup {
                    best_pairs.push(c);
                }
            }
        }
        progress(Progress {
            stage: "pairs",
            done: seeds.len(),
            total: seeds.len(),
        });
        best_pairs.sort_by(rank);
        // The same pairs in the other order: mistakes that do not commute (a swap of
        // masses after a tensor moved with the old mass).
        let reversed: Vec<Candidate> = best_pairs
            .iter()
            .take(options.beam)
            .filter_map(|p| reverse(p, &singles.ranked, table, quantities, &stack.values))
            .collect();
        best_pairs.extend(reversed);
        best_pairs.sort_by(rank);
        explaining = best_pairs.iter().filter(|c| explains(c)).cloned().collect();
        if explaining.is_empty() {
            // A greedy walk from the best pair.
            if let Some(mut walk) = best_pairs.first().cloned() {
                while walk.steps.len() < options.max_causes && !explains(&walk) {
                    progress(Progress {
                        stage: "walk",
                        done: walk.steps.len(),
                        total: options.max_causes,
                    });
                    let Ok(b) = Base::at(&walk, table, quantities, &stack.values) else {
                        break;
                    };
                    let s = score(&b, effect_floor);
                    match s.ranked.into_iter().next() {
                        Some(next) if next.max < 0.5 * walk.max => walk = next,
                        _ => break,
                    }
                }
                if explains(&walk) {
                    explaining.push(walk);
                } else {
                    best_pairs.insert(0, walk);
                }
            }
            if explaining.is_empty() {
                // Partial explanations: the best walk, then the best singles.
                partial = best_pairs.into_iter().take(1).collect();
            }
        }
    }
    let explained = !explaining.is_empty();
    let list = if explained {
        explaining.sort_by(rank);
        explaining
    } else {
        let take = 5 - partial.len();
        partial.extend(singles.ranked.iter().take(take).cloned());
        partial
    };
    d.verdict = if explained {
        Verdict::Explained
    } else {
        Verdict::Unexplained
    };
    d.causes = causes(
        model,
        &list,
        &singles.ranked,
        &stack,
        &joints,
        &before,
        table,
        quantities,
        tolerance,
        applied_to,
        explained,
    );
    let best = list.first().map_or(&start.residual, |c| &c.residual);
    d.series = series(&start.residual, best, &stack, &joints);
    if explained {
        d.edited = list.first().map(|c| (c.model.clone(), c.shift.clone()));
    }
    Ok(d)
}

/// `pair` applied in the other order, from the singles.
fn reverse(
    pair: &Candidate,
    singles: &[Candidate],
    table: &StateTable,
    quantities: Quantities,
    reference: &[f64],
) -> Option<Candidate> {
    let [first, second] = &pair.steps[..] else {
        return None;
    };
    let alike = |a: &Hypothesis, b: &Hypothesis| {
        a.kind == b.kind
            && a.subject == b.subject
            && (a.fitted_parameters() > 0 || a.parameters == b.parameters)
    };
    let seed = singles.iter().find(|s| alike(&s.steps[0], second))?;
    let b = Base::at(seed, table, quantities, reference).ok()?;
    let h = catalogue::hypotheses(&b.model).into_iter().find(|h| {
        h.kind == first.kind
            && h.subject == first.subject
            && (h.fitted_parameters() > 0 || h.parameters == first.parameters)
    })?;
    Some(b.evaluate(&h)?.0)
}

fn same_steps(a: &Candidate, b: &Candidate) -> bool {
    a.steps.len() == b.steps.len()
        && a.steps.iter().all(|s| {
            b.steps
                .iter()
                .any(|t| t.kind == s.kind && t.subject == s.subject && t.parameters == s.parameters)
        })
}

fn group_no_effect(hs: &[Hypothesis]) -> Vec<NoEffect> {
    let mut out: Vec<NoEffect> = Vec::new();
    for h in hs {
        match out.iter_mut().find(|e| e.kind == h.kind) {
            Some(e) => {
                if !e.subjects.contains(&h.subject) {
                    e.subjects.push(h.subject.clone());
                }
            }
            None => out.push(NoEffect {
                kind: h.kind,
                subjects: vec![h.subject.clone()],
            }),
        }
    }
    out
}

fn series(before: &[f64], after: &[f64], stack: &Stack, joints: &[String]) -> Vec<Series> {
    joints
        .iter()
        .enumerate()
        .map(|(j, name)| {
            let pick = |v: &[f64]| {
                v.iter()
                    .zip(&stack.joint)
                    .filter(|(_, k)| **k == j)
                    .map(|(x, _)| *x)
                    .collect::<Vec<f64>>()
            };
            Series {
                joint: name.clone(),
                before: pick(before),
                after: pick(after),
            }
        })
        .collect()
}

/// The causes of the ranked explanations (the first is the best); `explained`: the
/// others that explain as well are its alternatives.
#[allow(clippy::too_many_arguments)]
fn causes(
    model: &Model,
    explanations: &[Candidate],
    singles: &[Candidate],
    stack: &Stack,
    joints: &[String],
    before: &Residual,
    table: &StateTable,
    quantities: Quantities,
    tolerance: f64,
    applied_to: AppliedTo,
    explained: bool,
) -> Vec<Cause> {
    if explanations.is_empty() {
        return Vec::new();
    }
    let mut out = Vec::new();
    let probes = probe_states(model, table);
    // Alternatives of the best explanation (explained verdicts only).
    let alternatives: Vec<&Candidate> = if explained {
        explanations[1..].iter().take(8).collect()
    } else {
        Vec::new()
    };
    for (e, c) in explanations.iter().enumerate() {
        let after = Residual::of(&c.residual, stack, joints);
        for h in &c.steps {
            let alone = (c.steps.len() > 1)
                .then(|| {
                    singles
                        .iter()
                        .find(|s| s.steps[0].kind == h.kind && s.steps[0].subject == h.subject)
                        .map(|s| Residual::of(&s.residual, stack, joints))
                })
                .flatten();
            let indistinguishable = if e == 0 {
                alternatives
                    .iter()
                    .flat_map(|a| a.steps.iter().map(move |s| (a, s)))
                    .filter(|(_, s)| {
                        !c.steps
                            .iter()
                            .any(|t| t.kind == s.kind && t.subject == s.subject)
                            && (c.steps.len() == 1
                                || s.subject == h.subject
                                || s.subject.is_empty())
                    })
                    .map(|(a, s)| Alternative {
                        kind: s.kind,
                        subject: s.subject.clone(),
                        parameters: s.parameters.clone(),
                        separated_by: separate(c, a, &probes, quantities, tolerance),
                    })
                    .collect()
            } else {
                Vec::new()
            };
            let mut indistinguishable = indistinguishable;
            if matches!(
                h.form,
                catalogue::Form::Fitted(catalogue::Fitted::TensorTurn { .. })
            ) {
                // A fitted turn is what any of the rotation mistakes gives; the
                // authored inertial rpy would tell them apart.
                for kind in [
                    Kind::InertiaRotatedWrongWay,
                    Kind::RpyOrderSwapped,
                    Kind::DegreesAsRadians,
                ] {
                    indistinguishable.push(Alternative {
                        kind,
                        subject: h.subject.clone(),
                        parameters: h.parameters.clone(),
                        separated_by: None,
                    });
                }
            }
            out.push(Cause {
                kind: h.kind,
                subject: h.subject.clone(),
                parameters: h.parameters.clone(),
                residual_before: before.clone(),
                residual_after: after.clone(),
                residual_alone: alone,
                explanation: e,
                indistinguishable_from: indistinguishable,
                side: side(model, &c.model, &h.subject),
                applied_to,
                fix: fix(model, &c.model, h),
            });
        }
        if !explained && e >= 4 {
            break;
        }
    }
    out
}

/// States to tell hypotheses apart: as many at rest as moving, within the limits.
fn probe_states(model: &Model, table: &StateTable) -> StateTable {
    let mut t = sample_states(model, 32, 0x5eed, false);
    t.joints = table.joints.clone();
    t
}

/// The state of `probes` where the two candidates differ most, when above `tolerance`.
fn separate(
    a: &Candidate,
    b: &Candidate,
    probes: &StateTable,
    quantities: Quantities,
    tolerance: f64,
) -> Option<Separation> {
    let q = Quantities {
        tau: true,
        g: quantities.g,
        m: false,
    };
    let pa = predict::predict(&a.model, &predict::shifted(probes, &a.shift), q).ok()?;
    let pb = predict::predict(&b.model, &predict::shifted(probes, &b.shift), q).ok()?;
    let stack = Stack::new(&predict::table(&a.model, probes, false).ok()?, q);
    let mut best: Option<(f64, usize)> = None;
    let mut static_max = 0.0f64;
    for (k, (x, y)) in pa.iter().zip(&pb).enumerate() {
        let d = (x - y).abs();
        let row = &probes.rows[stack.state[k]];
        if row.qd.iter().chain(&row.qdd).all(|v| *v == 0.0) {
            static_max = static_max.max(d);
        }
        if best.is_none_or(|(m, _)| d > m) {
            best = Some((d, k));
        }
    }
    let (d, k) = best?;
    if d <= tolerance {
        return None;
    }
    let row = &probes.rows[stack.state[k]];
    Some(Separation {
        q: row.q.clone(),
        qd: row.qd.clone(),
        qdd: row.qdd.clone(),
        difference: d,
        needs_motion: static_max <= tolerance,
    })
}

/// Lint warnings and errors on `subject`.
fn flagged(model: &Model, subject: &[String]) -> usize {
    lint(model, &LintOptions::default())
        .findings
        .iter()
        .filter(|f| {
            f.severity >= Severity::Warning
                && subject.iter().any(|s| f.subject.contains(s.as_str()))
        })
        .count()
}

fn side(model: &Model, edited: &Model, subject: &[String]) -> Side {
    if subject.is_empty() {
        return Side::Unknown;
    }
    let (now, then) = (flagged(model, subject), flagged(edited, subject));
    match now.cmp(&then) {
        std::cmp::Ordering::Greater => Side::Model,
        std::cmp::Ordering::Less => Side::Reference,
        std::cmp::Ordering::Equal => Side::Unknown,
    }
}

/// The edited element of the hypothesis's subject, as URDF.
fn fix(model: &Model, edited: &Model, h: &Hypothesis) -> Option<String> {
    use crate::formats::Format;
    use crate::model::SourceFormat;
    let mut shown = edited.clone();
    if h.kind == Kind::JointOffset
        && let Some(j) = h.subject.first().and_then(|n| shown.joint_id(n))
    {
        // The offset as the joint's zero: its origin turned (or moved) by it.
        let offset = h
            .parameters
            .first()
            .and_then(Parameter::number)
            .unwrap_or(0.0);
        let joint = shown.joint(j).clone();
        let mut o = *joint.origin_coords();
        match joint.kind() {
            crate::model::JointKind::Prismatic => {
                o.translation += o.rotation * joint.axis().into_inner() * offset
            }
            _ => o.rotation *= nalgebra::Rotation3::from_axis_angle(&joint.axis(), offset),
        }
        shown.joint_mut(j).assume_origin(o);
    }
    let changed = |name: &String| match (shown.link_id(name), shown.joint_id(name)) {
        (Some(l), _) => model.link(l).inertial() != shown.link(l).inertial(),
        (None, Some(j)) => model.joint(j) != shown.joint(j),
        _ => false,
    };
    let subjects: Vec<&String> = h.subject.iter().filter(|n| changed(n)).collect();
    // The model's own format: the TOML tables that name the subject.
    let format = match model.format {
        SourceFormat::Kdl => Some(Format::Kdl),
        SourceFormat::Featherstone => Some(Format::Featherstone),
        SourceFormat::YoubotStore => Some(Format::YoubotStore),
        SourceFormat::Dh => Some(Format::Dh),
        SourceFormat::Urdf | SourceFormat::Code => None,
    };
    if let Some(text) = format.and_then(|f| crate::formats::write(&shown, f).ok()) {
        let mut blocks: Vec<String> = Vec::new();
        for line in text.lines() {
            if line.starts_with("[[") || blocks.is_empty() {
                blocks.push(String::new());
            }
            if let Some(b) = blocks.last_mut() {
                b.push_str(line);
                b.push('\n');
            }
        }
        let picked: String = blocks
            .iter()
            .filter(|b| {
                b.starts_with("[[") && subjects.iter().any(|n| b.contains(&format!("\"{n}\"")))
            })
            .cloned()
            .collect();
        if !picked.is_empty() {
            return Some(picked);
        }
    }
    let mut s = String::new();
    for name in subjects {
        if let Some(l) = shown.link_id(name) {
            s.push_str(&crate::formats::urdf::link_element(
                &shown.link(l).name,
                shown.link(l).inertial(),
            ));
        } else if let Some(j) = shown.joint_id(name) {
            s.push_str(&crate::formats::urdf::joint_element(&shown, j));
        }
    }
    if s.is_empty() && edited.gravity != model.gravity {
        let g = edited.gravity;
        s = format!(
            "gravity ({:.6}, {:.6}, {:.6}) m/s² in the root frame\n",
            g.x, g.y, g.z
        );
    }
    (!s.is_empty()).then_some(s)
}
