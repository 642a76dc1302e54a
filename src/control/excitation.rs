//! The excitation trajectory for identification (Swevers et al., "Optimal robot
//! excitation and identification", IEEE Trans. Robotics and Automation 13(5), 1997; the
//! seed thesis's §3.4.1): a finite [`Fourier`] series per joint whose coefficients
//! minimise the condition number of the stacked regressor
//! `K = [Y(q(t₁), q̇(t₁), q̈(t₁)); …; Y(q(t_M), …)]` (its eqs. 3.39–3.40) under position,
//! velocity and acceleration limits.
//!
//! - **The columns.** `τ = Y·π` has ten columns per body, some never excited or only in
//!   combinations (a fixed axis' inertias, a body's parameters that move with its
//!   parent's). `cond(K)` is taken over the *base* columns: those left by a greedy
//!   Gram–Schmidt pass over `K` of [`Settings::screening`] random series of the same
//!   form (a column whose residual is below 10⁻⁸ of its norm depends on the ones
//!   before it).
//! - **The start.** Each joint's last harmonic is fixed by the others so that the
//!   trajectory starts at rest: `Σ a_l = 0` (`q̇(0) = 0`) and `Σ l·b_l = 0`
//!   (`q̈(0) = 0`).
//! - **The limits** hold for all `t`, not only at the samples: they are imposed on the
//!   series' peak bounds ([`Fourier::bounds`]), `Σ |c_l|/(ω_f·l)` for the position's
//!   excursion and so on, and a violation costs `10⁶·(1 + excess)` above any
//!   condition number reached inside.
//! - **The search** is Nelder–Mead (argmin) from a deterministic start.
//!
//! ```
//! use semdyn::control::excitation::{Limits, Settings, optimise};
//! use semdyn::model::DynamicsView;
//! let model = semdyn::youbot::reference::store_model()?;
//! let view = DynamicsView::new(&model);
//! let hold = [0.0; 5]; // the candle in store angles
//! let limits = Limits { excursion: vec![0.8, 0.8], velocity: vec![0.8, 0.8], acceleration: vec![2.0, 2.0] };
//! let settings = Settings { iterations: 200, ..Settings::default() };
//! let best = optimise(&view, &hold, &[3, 4], &limits, &settings)?;
//! assert!(best.condition < best.initial_condition);
//! for j in 0..2 {
//!     let (p, v, a) = best.trajectory.bounds(j);
//!     assert!(p <= 0.8 + 1e-9 && v <= 0.8 + 1e-9 && a <= 2.0 + 1e-9);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::f64::consts::TAU;

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::DMatrix;

use super::trajectory::{Fourier, Trajectory, TrajectoryError};
use crate::dynamics::StateError;
use crate::dynamics::regressor::regressor;
use crate::model::DynamicsView;

/// The limits of each excited joint (model convention), about its hold angle.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// The largest |q − q_hold| \[rad\].
    pub excursion: Vec<f64>,
    /// The largest |q̇| \[rad/s\].
    pub velocity: Vec<f64>,
    /// The largest |q̈| \[rad/s²\].
    pub acceleration: Vec<f64>,
}

/// How the search runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The period T_f \[s\].
    pub period: f64,
    /// Harmonics per joint (N ≥ 3: two are fixed by the start at rest).
    pub harmonics: usize,
    /// Samples over one period in `K`.
    pub samples: usize,
    /// Random series whose stacked `K` decides the base columns.
    pub screening: usize,
    /// Nelder–Mead iterations.
    pub iterations: u64,
}

impl Default for Settings {
    /// T_f = 10 s (the thesis's sine period), N = 4, 100 samples, 4 screening
    /// series, 3000 iterations.
    fn default() -> Settings {
        Settings {
            period: 10.0,
            harmonics: 4,
            samples: 100,
            screening: 4,
            iterations: 3000,
        }
    }
}

/// The search's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Optimised {
    /// The series (excited joints in the order asked, about the hold angles).
    pub trajectory: Fourier,
    /// `cond(K)` over the base columns at the optimum.
    pub condition: f64,
    /// `cond(K)` at the start of the search.
    pub initial_condition: f64,
    /// How many base columns.
    pub base_columns: usize,
    /// The iterations run.
    pub iterations: u64,
}

/// Why no excitation could be optimised.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ExcitationError {
    /// A joint index past the model's joints, or repeated.
    #[error("joint {0} is not one of the model's joints, or is asked twice")]
    Joint(usize),
    /// Limits of another length than the joints, or not positive.
    #[error("the limits must be one positive finite value per excited joint")]
    Limits,
    /// Settings that cannot work (N < 3, no samples, a period that is not positive).
    #[error("the settings: {0}")]
    Settings(&'static str),
    /// The regressor refused a state.
    #[error("the regressor: {0}")]
    State(#[from] StateError),
    /// No column is excited.
    #[error("no inertial parameter is excited by these joints")]
    Unexcited,
    /// The trajectory could not be built.
    #[error(transparent)]
    Trajectory(#[from] TrajectoryError),
    /// The optimiser failed (argmin's message).
    #[error("the optimiser: {0}")]
    Optimiser(String),
}

/// The search problem: the decision vector is, per joint, `a_1 … a_{N−1}` then
/// `b_1 … b_{N−1}`.
struct Problem<'a> {
    view: &'a DynamicsView,
    hold: &'a [f64],
    joints: &'a [usize],
    limits: &'a Limits,
    settings: Settings,
    base: Vec<usize>,
}

impl Problem<'_> {
    fn omega(&self) -> f64 {
        TAU / self.settings.period
    }

    /// The series of decision vector `x`.
    fn series(&self, x: &[f64]) -> Result<Fourier, TrajectoryError> {
        let n = self.settings.harmonics;
        let free = n - 1;
        let mut a = Vec::with_capacity(self.joints.len());
        let mut b = Vec::with_capacity(self.joints.len());
        for k in 0..self.joints.len() {
            let xa = &x[2 * free * k..2 * free * k + free];
            let xb = &x[2 * free * k + free..2 * free * (k + 1)];
            let mut ak: Vec<f64> = xa.to_vec();
            ak.push(-xa.iter().sum::<f64>());
            let mut bk: Vec<f64> = xb.to_vec();
            let moment: f64 = xb.iter().enumerate().map(|(l, v)| (l + 1) as f64 * v).sum();
            bk.push(-moment / n as f64);
            a.push(ak);
            b.push(bk);
        }
        let q0: Vec<f64> = self.joints.iter().map(|&j| self.hold[j]).collect();
        Fourier::new(self.omega(), &q0, &a, &b)
    }

    /// How far the series' peaks pass the limits (0 inside).
    fn excess(&self, f: &Fourier) -> f64 {
        let mut e = 0.0;
        for k in 0..self.joints.len() {
            let (p, v, acc) = f.bounds(k);
            e += (p - self.limits.excursion[k]).max(0.0)
                + (v - self.limits.velocity[k]).max(0.0)
                + (acc - self.limits.acceleration[k]).max(0.0);
        }
        e
    }

    /// `K` of `f` over one period, all columns.
    fn stacked(&self, f: &Fourier) -> Result<DMatrix<f64>, StateError> {
        let dof = self.view.dof();
        let m = self.settings.samples;
        let mut k = DMatrix::zeros(dof * m, 10 * dof);
        let n = self.joints.len();
        let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut sq, mut sqd, mut sqdd) = (self.hold.to_vec(), vec![0.0; dof], vec![0.0; dof]);
        for s in 0..m {
            let t = self.settings.period * s as f64 / m as f64;
            f.sample(t, &mut q, &mut qd, &mut qdd);
            for (i, &j) in self.joints.iter().enumerate() {
                (sq[j], sqd[j], sqdd[j]) = (q[i], qd[i], qdd[i]);
            }
            let y = regressor(self.view, &sq, &sqd, &sqdd)?;
            k.view_mut((dof * s, 0), (dof, 10 * dof)).copy_from(&y);
        }
        Ok(k)
    }

    /// `cond` of `K`'s base columns (∞ when they are singular).
    fn condition(&self, k: &DMatrix<f64>) -> f64 {
        let base = k.select_columns(&self.base);
        let sv = base.singular_values();
        let (hi, lo) = sv
            .iter()
            .fold((0.0f64, f64::INFINITY), |(h, l), s| (h.max(*s), l.min(*s)));
        if lo > 0.0 { hi / lo } else { f64::INFINITY }
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let f = self.series(x)?;
        let excess = self.excess(&f);
        if excess > 0.0 {
            return Ok(1e6 * (1.0 + excess));
        }
        let k = self.stacked(&f)?;
        Ok(self.condition(&k).min(1e6))
    }
}

/// A generator of numbers uniform in [−1, 1) (xorshift64 from `seed`, not 0).
fn xorshift(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// The base columns: a greedy Gram–Schmidt pass over `K` of `series` random
/// decision vectors stacked (a column below 10⁻¹⁰ of the largest column is not
/// excited; one whose residual is below 10⁻⁸ of its norm depends on the ones
/// before it). Screening on trajectories of the same family, not
/// on independent states, keeps out a column that only independent `(q, q̇, q̈)` would
/// excite.
fn base_columns(
    problem: &Problem<'_>,
    start: &[f64],
    series: usize,
) -> Result<Vec<usize>, ExcitationError> {
    let mut uniform = xorshift(0x2545_F491_4F6C_DD1D);
    let mut blocks = Vec::with_capacity(series);
    for _ in 0..series {
        let x: Vec<f64> = start
            .iter()
            .map(|v| v.abs().max(1e-3) * 2.0 * uniform())
            .collect();
        blocks.push(problem.stacked(&problem.series(&x)?)?);
    }
    let rows: usize = blocks.iter().map(DMatrix::nrows).sum();
    let cols = blocks.first().map_or(0, DMatrix::ncols);
    let mut k = DMatrix::zeros(rows, cols);
    let mut at = 0;
    for b in &blocks {
        k.view_mut((at, 0), (b.nrows(), cols)).copy_from(b);
        at += b.nrows();
    }
    let largest = k.column_iter().fold(0.0f64, |m, c| m.max(c.norm()));
    let mut kept: Vec<nalgebra::DVector<f64>> = Vec::new();
    let mut base = Vec::new();
    for c in 0..k.ncols() {
        let col = k.column(c).into_owned();
        let norm = col.norm();
        if norm <= 1e-10 * largest {
            continue; // rounding: not excited
        }
        let mut r = col.clone();
        for u in &kept {
            let d = u.dot(&r);
            r -= u * d;
        }
        let rn = r.norm();
        if rn > 1e-8 * norm {
            kept.push(r / rn);
            base.push(c);
        }
    }
    Ok(base)
}

/// The excitation of `joints` (indices into the model's `q`) about the model angles
/// `hold` (every joint; the others stay there), within `limits`. See the
/// [module docs](self).
///
/// # Errors
/// [`ExcitationError`] for joints, limits or settings that cannot work, a state the
/// regressor refuses, or the optimiser's failure.
pub fn optimise(
    view: &DynamicsView,
    hold: &[f64],
    joints: &[usize],
    limits: &Limits,
    settings: &Settings,
) -> Result<Optimised, ExcitationError> {
    let dof = view.dof();
    if hold.len() != dof {
        return Err(ExcitationError::Joint(hold.len()));
    }
    for (i, &j) in joints.iter().enumerate() {
        if j >= dof || joints[..i].contains(&j) {
            return Err(ExcitationError::Joint(j));
        }
    }
    let n = joints.len();
    let ok = |v: &[f64]| v.len() == n && v.iter().all(|x| x.is_finite() && *x > 0.0);
    if n == 0 || !(ok(&limits.excursion) && ok(&limits.velocity) && ok(&limits.acceleration)) {
        return Err(ExcitationError::Limits);
    }
    if settings.harmonics < 3 {
        return Err(ExcitationError::Settings("at least 3 harmonics"));
    }
    if settings.samples == 0 || settings.screening == 0 {
        return Err(ExcitationError::Settings("no samples"));
    }
    if !(settings.period.is_finite() && settings.period > 0.0) {
        return Err(ExcitationError::Settings("the period is not positive"));
    }
    let mut problem = Problem {
        view,
        hold,
        joints,
        limits,
        settings: *settings,
        base: Vec::new(),
    };
    // The start: pseudo-random coefficients (a fixed seed), each joint's scaled to a
    // quarter of what its limits allow; then the simplex one step along each
    // coordinate.
    let free = settings.harmonics - 1;
    let omega = problem.omega();
    let mut uniform = xorshift(0x9E37_79B9_7F4A_7C15);
    let mut x0 = vec![0.0; 2 * free * n];
    for k in 0..n {
        let scale = 0.25
            * (limits.excursion[k] * omega)
                .min(limits.velocity[k])
                .min(limits.acceleration[k] / omega)
            / free as f64;
        for v in &mut x0[2 * free * k..2 * free * (k + 1)] {
            *v = scale * uniform();
        }
    }
    problem.base = base_columns(&problem, &x0, settings.screening)?;
    if problem.base.is_empty() {
        return Err(ExcitationError::Unexcited);
    }
    let f0 = problem.series(&x0)?;
    let initial_condition = problem.condition(&problem.stacked(&f0)?);
    let step = x0.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-3) * 0.5;
    let mut simplex = vec![x0.clone()];
    for i in 0..x0.len() {
        let mut p = x0.clone();
        p[i] += step;
        simplex.push(p);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-9)
        .map_err(|e| ExcitationError::Optimiser(e.to_string()))?;
    let result = Executor::new(&problem, solver)
        .configure(|s| s.max_iters(settings.iterations))
        .run()
        .map_err(|e| ExcitationError::Optimiser(e.to_string()))?;
    let state = result.state();
    let best = state.get_best_param().cloned().unwrap_or(x0);
    let trajectory = problem.series(&best)?;
    let condition = problem.condition(&problem.stacked(&trajectory)?);
    Ok(Optimised {
        trajectory,
        condition,
        initial_condition,
        base_columns: problem.base.len(),
        iterations: state.get_iter(),
    })
}

impl CostFunction for &Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        (*self).cost(x)
    }
}
