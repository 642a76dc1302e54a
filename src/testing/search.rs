//! The search for what explains a difference: the boundary first (the joint order,
//! the angle unit, the Jacobian convention, a shared zero), then the catalogue on
//! the dynamics, then the catalogue's kinematic edits, then a boundary mistake and a
//! catalogued one together.

use super::boundary::{BoundaryMistake, Declared, Triangle, ZeroReading};
use super::engine::{AngleUnit, JacobianConvention, JacobianRows};
use super::quantity::Quantity;
use super::report::{BoundaryFinding, Finding, KinematicCause, Residuals};
use super::values::{Probe, Reference, Values, differing_entries, largest};
use super::{Referee, RefereeError};
use crate::diagnose::catalogue::{Edit, Form, apply, hypotheses};
use crate::diagnose::{self, Verdict};
use crate::dynamics::kinematics::JacobianAxes;
use crate::formats::table::{StateRow, StateTable};

/// The search for what explains a difference.
pub(crate) struct Search<'a> {
    pub referee: &'a Referee,
    pub reference: &'a Reference<'a>,
    pub probes: &'a [Probe],
    pub user: &'a [Values],
    pub tolerances: &'a [(Quantity, f64)],
    pub declared: &'a Declared,
}

/// The dynamics quantities the catalogue diagnoses.
const DYNAMICS: [Quantity; 5] = [
    Quantity::InverseDynamics,
    Quantity::Gravity,
    Quantity::MassMatrix,
    Quantity::Coriolis,
    Quantity::ForwardDynamics,
];

impl Search<'_> {
    fn asked(&self) -> Vec<Quantity> {
        self.tolerances.iter().map(|t| t.0).collect()
    }

    /// The code's state and numbers under `remaps`, applied in turn.
    fn remapped(&self, remaps: &[Remap], upto: usize) -> (Vec<Probe>, Vec<Values>) {
        self.probes
            .iter()
            .zip(self.user)
            .take(upto)
            .map(|(p, v)| {
                remaps
                    .iter()
                    .fold((p.clone(), v.clone()), |(p, v), r| remap(r, &p, &v))
            })
            .unzip()
    }

    /// The largest difference per quantity under `remaps` (Jacobians in `axes`), over
    /// the first `upto` states.
    fn residuals(
        &self,
        remaps: &[Remap],
        axes: JacobianAxes,
        upto: usize,
        reference: &Reference<'_>,
    ) -> Result<Vec<(Quantity, f64)>, RefereeError> {
        let (probes, user) = self.remapped(remaps, upto);
        let asked = self.asked();
        let mut worst: Vec<(Quantity, f64)> = asked.iter().map(|&q| (q, 0.0)).collect();
        for (p, u) in probes.iter().zip(&user) {
            let o = reference.values(p, &asked, axes)?;
            for (q, w) in worst.iter_mut() {
                if let (Some(a), Some(b)) = (differing_entries(*q, u, &o), o.entries(*q)) {
                    *w = w.max(largest(&a, &b).0);
                }
            }
        }
        Ok(worst)
    }

    /// The residuals as a multiple of the tolerance (≤ 1: explained).
    fn score(&self, r: &[(Quantity, f64)]) -> f64 {
        r.iter()
            .zip(self.tolerances)
            .map(|((_, d), (_, t))| d / t)
            .fold(0.0, f64::max)
    }

    fn findings(&self, before: &[(Quantity, f64)], after: &[(Quantity, f64)]) -> Vec<Residuals> {
        before
            .iter()
            .zip(after)
            .zip(self.tolerances)
            .filter(|(((_, b), _), (_, t))| b > t)
            .map(|(((q, b), (_, a)), _)| Residuals {
                quantity: *q,
                before: *b,
                after: *a,
            })
            .collect()
    }

    pub fn run(&self) -> Result<Finding, RefereeError> {
        let axes = self.declared.jacobian.axes;
        let all = self.probes.len();
        let before = self.residuals(&[], axes, all, self.reference)?;
        // 1. Exact boundary candidates: the joint order, the unit, the Jacobian.
        let mut candidates: Vec<(BoundaryMistake, Vec<Remap>, JacobianAxes)> = Vec::new();
        let n = self.declared.names.len();
        let screen = all.min(4);
        let mut orders: Vec<(f64, Vec<usize>)> = Vec::new();
        if n > 1 {
            for p in permutations(n) {
                let r =
                    self.residuals(&[Remap::Permute(p.clone())], axes, screen, self.reference)?;
                orders.push((self.score(&r), p));
            }
            orders.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        for (_, p) in orders.into_iter().take(3) {
            // Ours `i` is its `p[i]`: at the position where it was sent the model's
            // joint `i`, it reads its joint `p[i]`.
            let declared_names: Vec<String> = self
                .declared
                .order
                .iter()
                .map(|&i| self.declared.names[i].clone())
                .collect();
            let used: Vec<String> = self
                .declared
                .order
                .iter()
                .map(|&i| self.declared.names[p[i]].clone())
                .collect();
            candidates.push((
                BoundaryMistake::JointOrder {
                    declared: declared_names,
                    used,
                },
                vec![Remap::Permute(p)],
                axes,
            ));
        }
        if self.declared.revolute.iter().any(|&r| r) {
            let declared_unit = self.declared.conventions.angles;
            let used = match declared_unit {
                AngleUnit::Radians => AngleUnit::Degrees,
                AngleUnit::Degrees => AngleUnit::Radians,
            };
            // The code reads the numbers it is sent in `used`: its state in radians is
            // ours times the ratio of the units.
            let ratio = declared_unit.per_radian() / used.per_radian();
            let s: Vec<f64> = self
                .declared
                .revolute
                .iter()
                .map(|&r| if r { ratio } else { 1.0 })
                .collect();
            candidates.push((
                BoundaryMistake::AngleUnit {
                    declared: declared_unit,
                    used,
                },
                vec![Remap::Scale(s)],
                axes,
            ));
        }
        if self.tolerances.iter().any(|t| t.0 == Quantity::MassMatrix) {
            for filled in [Triangle::Upper, Triangle::Lower] {
                candidates.push((
                    BoundaryMistake::MassMatrixTriangle { filled },
                    vec![Remap::Symmetrize(filled)],
                    axes,
                ));
            }
        }
        if self.tolerances.iter().any(|t| t.0 == Quantity::Jacobian) {
            let other = match axes {
                JacobianAxes::Local => JacobianAxes::WorldAligned,
                JacobianAxes::WorldAligned => JacobianAxes::Local,
            };
            let flip = |r: JacobianRows| match r {
                JacobianRows::LinearFirst => JacobianRows::AngularFirst,
                JacobianRows::AngularFirst => JacobianRows::LinearFirst,
            };
            let d = self.declared.jacobian;
            for (remaps, a, rows) in [
                (vec![Remap::SwapJacobianRows], axes, flip(d.rows)),
                (vec![], other, d.rows),
                (vec![Remap::SwapJacobianRows], other, flip(d.rows)),
            ] {
                candidates.push((
                    BoundaryMistake::JacobianConvention {
                        declared: d,
                        used: JacobianConvention { axes: a, rows },
                    },
                    remaps,
                    a,
                ));
            }
        }
        let mut best: Option<(f64, BoundaryFinding, Vec<Remap>)> = None;
        for (mistake, remaps, a) in candidates {
            let after = self.residuals(&remaps, a, all, self.reference)?;
            let s = self.score(&after);
            if best.as_ref().is_none_or(|b| s < b.0) {
                let finding = BoundaryFinding {
                    mistake,
                    residuals: self.findings(&before, &after),
                    explains: s <= 1.0,
                };
                best = Some((s, finding, remaps));
            }
        }
        if let Some((s, f, _)) = &best
            && *s <= 1.0
        {
            return Ok(Finding::Boundary(f.clone()));
        }
        // 2. A zero shared by several joints (fitted).
        if let Some(f) = self.zero_shift(&before)? {
            return Ok(Finding::Boundary(f));
        }
        // 3. The catalogue, on the dynamics.
        let differs = |q: Quantity| {
            before
                .iter()
                .zip(self.tolerances)
                .any(|((x, d), (_, t))| *x == q && d > t)
        };
        let dynamics_differ = DYNAMICS.iter().any(|&q| differs(q));
        let mut diagnosis = None;
        if dynamics_differ && let Some(table) = self.table(&[]) {
            let d = diagnose::diagnose(
                &self.reference.model.clone(),
                &diagnose::Reference::Table(table),
                &self.options(),
            )?;
            if d.verdict == Verdict::Explained && self.kinematics_explained(&d)? {
                return Ok(Finding::Model {
                    boundary: None,
                    diagnosis: Box::new(d),
                });
            }
            diagnosis = Some(Box::new(d));
        }
        // 4. Kinematics: the catalogue's edits of origins and axes.
        if !dynamics_differ
            && (differs(Quantity::Pose) || differs(Quantity::Jacobian))
            && let Some(k) = self.kinematic(&before)?
        {
            return Ok(Finding::Kinematic(k));
        }
        // 5. A boundary mistake and a catalogued one together.
        let partial = best.filter(|(s, ..)| *s < self.score(&before) / 10.0);
        if let Some((_, f, remaps)) = &partial
            && dynamics_differ
            && let Some(table) = self.table(remaps)
        {
            let d = diagnose::diagnose(
                &self.reference.model.clone(),
                &diagnose::Reference::Table(table),
                &self.options(),
            )?;
            if d.verdict == Verdict::Explained {
                return Ok(Finding::Model {
                    boundary: Some(f.clone()),
                    diagnosis: Box::new(d),
                });
            }
        }
        Ok(Finding::Unexplained {
            boundary: partial.map(|(_, f, _)| f),
            diagnosis,
        })
    }

    /// Whether the poses and Jacobians agree with the model `d` explains the
    /// dynamics with (a flipped axis shows in both; a mass in grams in neither).
    fn kinematics_explained(&self, d: &diagnose::Diagnosis) -> Result<bool, RefereeError> {
        let kinematic = self
            .tolerances
            .iter()
            .any(|t| matches!(t.0, Quantity::Pose | Quantity::Jacobian));
        if !kinematic {
            return Ok(true);
        }
        let Some((edited, offsets)) = &d.edited else {
            return Ok(false);
        };
        let reference = Reference::new(edited, self.reference.links.clone());
        // The edited model reads the table's angle plus its offsets.
        let r = self.residuals(
            &[Remap::Shift(offsets.clone())],
            self.declared.jacobian.axes,
            self.probes.len(),
            &reference,
        )?;
        Ok(r.iter()
            .zip(self.tolerances)
            .filter(|((q, _), _)| matches!(q, Quantity::Pose | Quantity::Jacobian))
            .all(|((_, d), (_, t))| d <= t))
    }

    fn options(&self) -> diagnose::Options {
        let mut o = self.referee.options;
        if self.referee.tolerance.is_some() {
            o.tolerance = self.referee.tolerance;
        }
        o
    }

    /// The code's dynamics as a table of its model (after `remaps`): τ, g, M at each
    /// state; forward dynamics as τ at the accelerations it gave; `C·q̇ + g` as τ at
    /// rest accelerations.
    fn table(&self, remaps: &[Remap]) -> Option<StateTable> {
        let (probes, user) = self.remapped(remaps, self.probes.len());
        let has = |f: fn(&Values) -> bool| user.iter().all(f);
        let tau = has(|v| v.tau.is_some());
        let g = has(|v| v.g.is_some());
        let fd = has(|v| v.fd.is_some());
        let c = has(|v| v.c.is_some()) && g;
        let mut rows = Vec::new();
        for (p, v) in probes.iter().zip(&user) {
            let base = StateRow {
                q: p.q.clone(),
                qd: p.qd.clone(),
                qdd: p.qdd.clone(),
                tau: None,
                g: v.g.clone(),
                m: v.m.clone(),
                external: Vec::new(),
            };
            let with_tau = tau || fd || c;
            if tau || !with_tau {
                rows.push(StateRow {
                    tau: v.tau.clone(),
                    ..base.clone()
                });
            }
            if fd && let Some(a) = &v.fd {
                rows.push(StateRow {
                    qdd: a.clone(),
                    tau: Some(p.tau.clone()),
                    ..base.clone()
                });
            }
            if c && let (Some(cq), Some(gq)) = (&v.c, &v.g) {
                rows.push(StateRow {
                    qdd: vec![0.0; p.q.len()],
                    tau: Some(cq.iter().zip(gq).map(|(a, b)| a + b).collect()),
                    ..base
                });
            }
        }
        let t = StateTable {
            joints: self.declared.names.clone(),
            rows,
        };
        let q = diagnose::predict::Quantities::of(&t);
        (q.tau || q.g || q.m).then_some(t)
    }

    /// Several joints' angles shifted by one fitted zero: accepted only when it
    /// accounts for every difference and the states tell at least two offsets (a
    /// single joint's offset is the catalogue's `joint_offset`).
    fn zero_shift(
        &self,
        before: &[(Quantity, f64)],
    ) -> Result<Option<BoundaryFinding>, RefereeError> {
        let d = self.declared;
        let n = d.names.len();
        let axes = d.jacobian.axes;
        let all = self.probes.len();
        let declared_zero: Vec<f64> = (0..n).map(|i| d.zero[i] / d.scale[i]).collect();
        let candle: Option<Vec<f64>> =
            (n == crate::youbot::joints::JOINT_COUNT && d.revolute.iter().all(|&r| r)).then(|| {
                crate::youbot::angles::CandleOffsets::default()
                    .as_array()
                    .to_vec()
            });
        let mut starts: Vec<(ZeroReading, Vec<f64>)> = vec![(ZeroReading::Shifted, vec![0.0; n])];
        if declared_zero.iter().any(|&z| z != 0.0) {
            starts.push((ZeroReading::DeclaredZeroNotApplied, declared_zero.clone()));
            starts.push((
                ZeroReading::DeclaredZeroReversed,
                declared_zero.iter().map(|z| 2.0 * z).collect(),
            ));
        }
        if let Some(c) = &candle {
            starts.push((ZeroReading::RawForCandle, c.iter().map(|x| -x).collect()));
            starts.push((ZeroReading::CandleForRaw, c.clone()));
        }
        let tolerances: Vec<f64> = self.tolerances.iter().map(|t| t.1).collect();
        let asked = self.asked();
        let mut f = |z: &[f64]| -> Option<Vec<f64>> {
            let (probes, user) = self.remapped(&[Remap::Shift(z.to_vec())], all);
            let mut r = Vec::new();
            for (p, u) in probes.iter().zip(&user) {
                let o = self.reference.values(p, &asked, axes).ok()?;
                for (q, t) in asked.iter().zip(&tolerances) {
                    if let (Some(a), Some(b)) = (differing_entries(*q, u, &o), o.entries(*q)) {
                        r.extend(a.iter().zip(&b).map(|(x, y)| (x - y) / t));
                    }
                }
            }
            Some(r)
        };
        let points: Vec<Vec<f64>> = starts.iter().map(|s| s.1.clone()).collect();
        let Some(solution) = diagnose::fit::least_squares(&mut f, &points, &vec![1e-7; n]) else {
            return Ok(None);
        };
        let z = solution.x;
        let after = self.residuals(&[Remap::Shift(z.clone())], axes, all, self.reference)?;
        if self.score(&after) > 1.0 {
            return Ok(None);
        }
        // Which offsets the states tell: moving one changes the numbers beyond the
        // tolerance.
        let mut offsets = Vec::with_capacity(n);
        for i in 0..n {
            let mut moved = z.clone();
            moved[i] += 0.05;
            let r = self.residuals(&[Remap::Shift(moved)], axes, all, self.reference)?;
            offsets.push((self.score(&r) > 2.0).then_some(z[i]));
        }
        let matches = |target: &[f64]| {
            offsets.iter().zip(target).all(|(o, t)| {
                o.is_none_or(|x| {
                    let d = (x - t).rem_euclid(core::f64::consts::TAU);
                    d.min(core::f64::consts::TAU - d) < 1e-3
                })
            })
        };
        let reading = starts
            .iter()
            .skip(1)
            .find(|(_, t)| matches(t))
            .map_or(ZeroReading::Shifted, |s| s.0);
        // A shift of one joint alone is the catalogue's `joint_offset`, unless it is
        // the declared zero.
        let told = offsets
            .iter()
            .filter(|o| o.is_some_and(|x| x.abs() > 1e-9))
            .count();
        if told < 2 && reading == ZeroReading::Shifted {
            return Ok(None);
        }
        Ok(Some(BoundaryFinding {
            mistake: BoundaryMistake::AngleZero { offsets, reading },
            residuals: self.findings(before, &after),
            explains: true,
        }))
    }

    /// The catalogue's kinematic edits (origins, axes), each alone, on poses and
    /// Jacobians.
    fn kinematic(
        &self,
        before: &[(Quantity, f64)],
    ) -> Result<Option<KinematicCause>, RefereeError> {
        let model = self.reference.model;
        let axes = self.declared.jacobian.axes;
        let mut best: Option<(f64, KinematicCause)> = None;
        for h in hypotheses(model) {
            let Form::Exact(edits) = &h.form else {
                continue;
            };
            if !edits
                .iter()
                .all(|e| matches!(e, Edit::Origin { .. } | Edit::Axis { .. }))
            {
                continue;
            }
            let mut edited = model.clone();
            let mut shift = vec![0.0; self.declared.names.len()];
            apply(&mut edited, &mut shift, edits);
            let reference = Reference::new(&edited, self.reference.links.clone());
            let after = self.residuals(&[], axes, self.probes.len(), &reference)?;
            let s = self.score(&after);
            if s <= 1.0 && best.as_ref().is_none_or(|b| s < b.0) {
                best = Some((
                    s,
                    KinematicCause {
                        kind: h.kind,
                        subject: h.subject.clone(),
                        parameters: h.parameters.clone(),
                        residuals: self.findings(before, &after),
                    },
                ));
            }
        }
        Ok(best.map(|b| b.1))
    }
}

/// How the code's internal state is read from what it was sent, under a hypothesis:
/// its state is `Remap` of ours, and its numbers are of that state.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Remap {
    /// Coordinate `i` of ours is its coordinate `p[i]`.
    Permute(Vec<usize>),
    /// Its positions, velocities and accelerations are ours times the scale.
    Scale(Vec<f64>),
    /// Its positions are ours plus the shift.
    Shift(Vec<f64>),
    /// Its Jacobian rows are in the other order.
    SwapJacobianRows,
    /// Its mass matrix is right in one triangle only.
    Symmetrize(Triangle),
}

fn permuted(x: &[f64], p: &[usize]) -> Vec<f64> {
    let mut y = vec![0.0; x.len()];
    for (i, &pi) in p.iter().enumerate() {
        y[pi] = x[i];
    }
    y
}

/// `(probe, values)` as the code's state and numbers under `remap`.
pub(crate) fn remap(r: &Remap, p: &Probe, v: &Values) -> (Probe, Values) {
    let mut p = p.clone();
    let mut v = v.clone();
    match r {
        Remap::Permute(perm) => {
            let n = perm.len();
            for x in [&mut p.q, &mut p.qd, &mut p.qdd, &mut p.tau] {
                *x = permuted(x, perm);
            }
            for x in [&mut v.tau, &mut v.g, &mut v.c, &mut v.fd]
                .into_iter()
                .flatten()
            {
                *x = permuted(x, perm);
            }
            if let Some(m) = &mut v.m {
                let mut out = vec![0.0; n * n];
                for i in 0..n {
                    for j in 0..n {
                        out[perm[i] * n + perm[j]] = m[i * n + j];
                    }
                }
                *m = out;
            }
            for j in v.jacobians.iter_mut().flatten() {
                let mut out = vec![0.0; 6 * n];
                for r in 0..6 {
                    for i in 0..n {
                        out[r * n + perm[i]] = j[r * n + i];
                    }
                }
                *j = out;
            }
        }
        Remap::Scale(s) => {
            for x in [&mut p.q, &mut p.qd, &mut p.qdd] {
                for (a, k) in x.iter_mut().zip(s) {
                    *a *= k;
                }
            }
            if let Some(fd) = &mut v.fd {
                for (a, k) in fd.iter_mut().zip(s) {
                    *a *= k;
                }
            }
        }
        Remap::Shift(z) => {
            for (a, k) in p.q.iter_mut().zip(z) {
                *a += k;
            }
        }
        Remap::Symmetrize(t) => {
            if let Some(m) = &mut v.m {
                let n = (m.len() as f64).sqrt().round() as usize;
                for i in 0..n {
                    for j in i + 1..n {
                        match t {
                            Triangle::Upper => m[j * n + i] = m[i * n + j],
                            Triangle::Lower => m[i * n + j] = m[j * n + i],
                        }
                    }
                }
            }
        }
        Remap::SwapJacobianRows => {
            for j in v.jacobians.iter_mut().flatten() {
                let n = j.len() / 6;
                let (top, bottom) = j.split_at_mut(3 * n);
                top.swap_with_slice(bottom);
            }
        }
    }
    (p, v)
}

/// Every permutation of `0..n` but the identity when `n ≤ 7`; beyond, every
/// exchange of two and the reversal.
pub(crate) fn permutations(n: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    if n <= 7 {
        // Heap's algorithm (B. R. Heap, "Permutations by interchanges", 1963).
        let mut a: Vec<usize> = (0..n).collect();
        let mut c = vec![0usize; n];
        let mut i = 0;
        while i < n {
            if c[i] < i {
                if i % 2 == 0 {
                    a.swap(0, i);
                } else {
                    a.swap(c[i], i);
                }
                out.push(a.clone());
                c[i] += 1;
                i = 0;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
    } else {
        for i in 0..n {
            for j in i + 1..n {
                let mut a: Vec<usize> = (0..n).collect();
                a.swap(i, j);
                out.push(a);
            }
        }
        out.push((0..n).rev().collect());
    }
    out
}
