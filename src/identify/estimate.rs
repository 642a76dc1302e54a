//! The estimators: parameters from a [`Stack`] and a prior.
//!
//! Every method returns the **full** parameter vector (so that a model can be written
//! from it), and the base parameters it determines.
//!
//! - **Columns.** Each column of `W` is scaled to unit norm before anything is solved
//!   (an unexcited column keeps scale 1; friction and armature columns to norm 2,
//!   so that the pivoting prefers them), so that kilograms and kg·m²
//!   weigh alike;
//!   the base ([`Base::of`], relative tolerance [`FitOptions::rank_tolerance`]) is
//!   that of the scaled `W`, so the excitation decides which combinations are
//!   identified.
//! - **Ordinary least squares** (`Ols`): the base parameters minimising `‖W_b·π_b − y‖`;
//!   the parameters the base leaves dependent keep the prior's values, and the
//!   independent ones take `π₁ = π_b − β·π₂` (Gautier 1991), so every torque the data
//!   can see is the fitted one.
//! - **Weighted** (`Wls`): each joint's rows divided by the standard deviation of its
//!   OLS residuals, then OLS again (Gautier & Poignet, "Extended Kalman filtering and
//!   weighted least squares dynamic identification of robot", Control Engineering
//!   Practice 2001): joints of noisier torque count less.
//! - **Ridge** (`Ridge`): the full vector minimising `‖W̃·π̃ − y‖² + λ·Σ_k w_k·(π̃_k −
//!   π̃⁰_k)²` (Tikhonov toward the prior in the scaled parameters `π̃ = D·π`, `w_k` 1 for
//!   a body's parameter and 10⁻⁶ for friction and armature): where the data say
//!   little, the prior wins; `λ` is [`FitOptions::ridge`].
//! - **Physical** (`Physical`): the least squares of the data plus a small pull
//!   toward the prior (the ridge's, with `λ` = [`FitOptions::prior_weight`]: it only
//!   fixes what the data cannot see), subject to every body's pseudo-inertia being
//!   positive definite ([`physical`]: positive mass, positive-definite
//!   inertia, the triangle inequality) and friction and armature ≥ 0. That set is
//!   convex (Wensing, Kim & Slotine 2018: a linear matrix inequality per body) and the
//!   cost a convex quadratic, so the problem has one optimum; it is found by ADMM
//!   (Boyd et al. 2011) on the QR-compressed problem (`‖W̃·x − y‖² = ‖R·x − Qᵀy‖² +
//!   const`): a linear solve, then each pseudo-inertia projected onto `J ⪰ ε·1`
//!   (eigenvalues clipped), with ρ balanced between the primal and dual residuals,
//!   started from the OLS solution.
//!   The estimate is read from the projected side, so it is consistent exactly.

use nalgebra::{DMatrix, DVector, Matrix4};

use super::base::Base;
use super::physical::{self, BodyParameters};
use super::stack::{Parameter, Stack};
use crate::dynamics::regressor::PARAMETERS_PER_BODY;

/// An estimator (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Ordinary least squares on the base parameters.
    Ols,
    /// Weighted by each joint's residual noise.
    Wls,
    /// Ridge toward the prior.
    Ridge,
    /// Physically consistent (log-Cholesky, Levenberg–Marquardt).
    Physical,
}

/// The estimators' settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// The estimator.
    pub method: Method,
    /// A scaled column is dependent below this `|R_ii|` relative to the first.
    pub rank_tolerance: f64,
    /// The ridge's `λ`.
    pub ridge: f64,
    /// The physical fit's pull toward the prior.
    pub prior_weight: f64,
    /// The physical fit's most ADMM iterations.
    pub iterations: usize,
}

impl Default for FitOptions {
    /// OLS; rank tolerance 10⁻⁶; ridge `λ` 10⁻⁵; prior weight 10⁻⁸; at most 20 000 ADMM iterations.
    fn default() -> Self {
        FitOptions {
            method: Method::Ols,
            rank_tolerance: 1e-6,
            ridge: 1e-5,
            prior_weight: 1e-8,
            iterations: 20_000,
        }
    }
}

/// Why a fit failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// The stack has no rows.
    #[error("no samples to fit: every joint row is inside the reversal band or the phase is empty")]
    NoRows,
    /// The prior's length is not the stack's column count.
    #[error("the prior has {found} parameters, the stack {expected} columns")]
    Prior {
        /// The stack's columns.
        expected: usize,
        /// The prior's.
        found: usize,
    },
    /// A prior body is not physical, so the physical fit cannot start from it.
    #[error(
        "the prior's body {body} is not physical (its pseudo-inertia is not positive definite)"
    )]
    PriorNotPhysical {
        /// The body (1-based).
        body: usize,
    },
    /// A linear solve failed (the base columns are singular).
    #[error("the least-squares solve failed: the base columns are singular")]
    Singular,
}

/// A fit's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The full parameter vector, in the stack's column order.
    pub pi: DVector<f64>,
    /// The base of the (scaled) stack.
    pub base: Base,
    /// The base parameters of [`pi`](Self::pi).
    pub base_values: DVector<f64>,
    /// Each base parameter's relative standard deviation `σ_k / |π_b,k|` (from
    /// `σ²·(W_bᵀ·W_b)⁻¹` with the residuals' `σ²`; Khalil & Dombre, *Modeling,
    /// Identification and Control of Robots*, §12.3.4).
    pub relative_deviation: Vec<f64>,
    /// The condition number of the scaled base columns.
    pub condition: f64,
    /// Each base column's norm over the torques' norm: times a base parameter, the
    /// RMS of its term relative to the torque's RMS.
    pub column_effect: Vec<f64>,
    /// Each joint coordinate's residual standard deviation on the fitted rows \[N·m\].
    pub sigma: Vec<f64>,
    /// The physical fit's iterations (0 for the linear ones).
    pub iterations: usize,
}

/// The scale of each of the stack's columns: its norm (1 for an unexcited column),
/// halved for the friction and armature columns so that they weigh twice as much as
/// a body's: where an armature and a body parameter are one combination (J1's
/// armature and link 1's `Izz` about the vertical axis), the column pivoting takes the
/// armature as the independent parameter, and the body keeps the prior's value.
pub(crate) fn scales(w: &DMatrix<f64>, parameters: &[Parameter]) -> DVector<f64> {
    let norms: Vec<f64> = w.column_iter().map(|c| c.norm()).collect();
    let top = norms.iter().copied().fold(0.0, f64::max);
    DVector::from_iterator(
        norms.len(),
        norms.iter().enumerate().map(|(k, &n)| {
            let extra = !matches!(parameters.get(k), Some(Parameter::Body { .. }) | None);
            match (n > 1e-12 * top, extra) {
                (false, _) => 1.0,
                (true, false) => n,
                (true, true) => 0.5 * n,
            }
        }),
    )
}

/// The regulariser's weight per column: 1 for a body's parameter, 10⁻⁶ for friction
/// and armature (the prior rarely has them: they are kept from being undetermined,
/// not pulled toward it).
fn pull(parameters: &[Parameter], p: usize) -> DVector<f64> {
    DVector::from_iterator(
        p,
        (0..p).map(|k| match parameters.get(k) {
            Some(Parameter::Body { .. }) | None => 1.0,
            Some(_) => 1e-6,
        }),
    )
}

/// `min ‖a·x − b‖` by SVD (`a` of full column rank, as base columns are).
fn solve(a: &DMatrix<f64>, b: &DVector<f64>) -> Result<DVector<f64>, FitError> {
    a.clone()
        .svd(true, true)
        .solve(b, 1e-14)
        .map_err(|_| FitError::Singular)
}

/// Per-joint standard deviations of residuals `r` on rows of joints `joint`.
fn joint_sigma(r: &DVector<f64>, joint: &[usize], dof: usize) -> Vec<f64> {
    let mut sum = vec![0.0; dof];
    let mut count = vec![0usize; dof];
    for (k, &j) in joint.iter().enumerate() {
        sum[j] += r[k] * r[k];
        count[j] += 1;
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &c)| if c > 0 { (s / c as f64).sqrt() } else { 0.0 })
        .collect()
}

/// The fit of `stack` from `prior` (full vector, stack order) with the parameters
/// `parameters` describes (see the [module docs](self)).
///
/// # Errors
/// [`FitError`] for an empty stack, a prior of another length, a non-physical prior
/// body for the physical fit, or a singular solve.
pub fn fit(
    stack: &Stack,
    parameters: &[Parameter],
    prior: &DVector<f64>,
    options: &FitOptions,
) -> Result<Fit, FitError> {
    let (n, p) = stack.w.shape();
    if n == 0 {
        return Err(FitError::NoRows);
    }
    if prior.len() != p {
        return Err(FitError::Prior {
            expected: p,
            found: prior.len(),
        });
    }
    let dof = stack.joint.iter().copied().max().map_or(0, |j| j + 1);
    let d = scales(&stack.w, parameters);
    let weights = pull(parameters, p);
    let mut ws = stack.w.clone();
    for (k, mut c) in ws.column_iter_mut().enumerate() {
        c /= d[k];
    }
    let base = Base::of(&ws, options.rank_tolerance);
    // Scaled parameters: π̃ = D·π.
    let prior_s = prior.component_mul(&d);
    let ols = |weights: Option<&[f64]>| -> Result<DVector<f64>, FitError> {
        let mut a = base.columns(&ws);
        let mut b = stack.y.clone();
        if let Some(w) = weights {
            for r in 0..n {
                let s = 1.0 / w[stack.joint[r]].max(1e-12);
                a.row_mut(r).scale_mut(s);
                b[r] *= s;
            }
        }
        let pb = solve(&a, &b)?;
        Ok(expand(&base, &pb, &prior_s))
    };
    let mut iterations = 0;
    let pi_s = match options.method {
        Method::Ols => ols(None)?,
        Method::Wls => {
            let first = ols(None)?;
            let sigma = joint_sigma(&(&ws * &first - &stack.y), &stack.joint, dof);
            ols(Some(&sigma))?
        }
        Method::Ridge => ridge(&ws, &stack.y, &prior_s, &(weights * options.ridge))?,
        Method::Physical => {
            let start = ols(None)?;
            let (x, it) = physical_fit(
                &ws, &stack.y, &d, &weights, parameters, prior, &start, options,
            )?;
            iterations = it;
            x
        }
    };
    let residual = &ws * &pi_s - &stack.y;
    let sigma = joint_sigma(&residual, &stack.joint, dof);
    let pi = pi_s.component_div(&d);
    let scaled_base_values = base.reduce(&pi_s);
    let wb = base.columns(&ws);
    // The base in the model's units: β relates scaled columns, β_ik·d_k/d_i unscaled.
    let mut base_units = base.clone();
    for (i, &a) in base.independent.iter().enumerate() {
        for (k, &b) in base.dependent.iter().enumerate() {
            base_units.beta[(i, k)] *= d[b] / d[a];
        }
    }
    let base_values = base_units.reduce(&pi);
    let sv = wb.clone().singular_values();
    let (hi, lo) = sv
        .iter()
        .fold((0.0f64, f64::INFINITY), |(h, l), s| (h.max(*s), l.min(*s)));
    let condition = if lo > 0.0 { hi / lo } else { f64::INFINITY };
    let dofs = (n.saturating_sub(base.rank())).max(1) as f64;
    let s2 = residual.norm_squared() / dofs;
    let covariance = (wb.transpose() * &wb).try_inverse();
    let relative_deviation = (0..base.rank())
        .map(|i| {
            let var = covariance
                .as_ref()
                .map_or(f64::INFINITY, |c| c[(i, i)] * s2);
            let v = scaled_base_values[i];
            if v.abs() > 0.0 {
                var.sqrt() / v.abs()
            } else {
                f64::INFINITY
            }
        })
        .collect();
    let y_norm = stack.y.norm().max(1e-300);
    let column_effect = base_units
        .independent
        .iter()
        .map(|&k| d[k] / y_norm)
        .collect();
    Ok(Fit {
        pi,
        column_effect,
        base: base_units,
        base_values,
        relative_deviation,
        condition,
        sigma,
        iterations,
    })
}

/// The full scaled vector of base values `pb`: dependent parameters at the prior's,
/// independent ones `π_b − β·π₂`.
fn expand(base: &Base, pb: &DVector<f64>, prior: &DVector<f64>) -> DVector<f64> {
    let mut x = prior.clone();
    let p2 = DVector::from_iterator(
        base.dependent.len(),
        base.dependent.iter().map(|&k| prior[k]),
    );
    let p1 = pb - &base.beta * p2;
    for (i, &k) in base.independent.iter().enumerate() {
        x[k] = p1[i];
    }
    x
}

/// The ridge solution in scaled units: `(WᵀW + diag(λ))·δ = Wᵀ·(y − W·π⁰)`.
fn ridge(
    w: &DMatrix<f64>,
    y: &DVector<f64>,
    prior: &DVector<f64>,
    lambda: &DVector<f64>,
) -> Result<DVector<f64>, FitError> {
    let normal = w.transpose() * w + DMatrix::from_diagonal(&lambda.map(|l| l.max(0.0)));
    let rhs = w.transpose() * (y - w * prior);
    let delta = normal.cholesky().ok_or(FitError::Singular)?.solve(&rhs);
    Ok(prior + delta)
}

/// The physical fit (see the [module docs](self)); returns the scaled vector and the
/// iterations.
#[allow(clippy::too_many_arguments)]
fn physical_fit(
    ws: &DMatrix<f64>,
    y: &DVector<f64>,
    d: &DVector<f64>,
    weights: &DVector<f64>,
    parameters: &[Parameter],
    prior: &DVector<f64>,
    start: &DVector<f64>,
    options: &FitOptions,
) -> Result<(DVector<f64>, usize), FitError> {
    let p = ws.ncols();
    // ½‖W̃·x − y‖² = ½‖R·x − Qᵀy‖² + const, x = π̃ = D·π.
    let qr = ws.clone().qr();
    let r = qr.r();
    let c = qr.q().transpose() * y;
    let x0 = prior.component_mul(d);
    let mu = options.prior_weight.max(0.0);
    let bodies = parameters
        .iter()
        .filter(|q| matches!(q, Parameter::Body { k: 0, .. }))
        .count();
    let first_extra = PARAMETERS_PER_BODY * bodies;
    // The constraint map L: x ↦ (J₁/s₁, …, J_B/s_B as 16-vectors, the extras), each
    // body's pseudo-inertia scaled by its prior's norm so that the blocks weigh alike.
    let mut scale = Vec::with_capacity(bodies);
    for b in 0..bodies {
        let body: BodyParameters = core::array::from_fn(|k| prior[PARAMETERS_PER_BODY * b + k]);
        if !physical::Consistency::of(&body).is_physical() {
            return Err(FitError::PriorNotPhysical { body: b + 1 });
        }
        scale.push(physical::pseudo_inertia(&body).norm());
    }
    let rows = 16 * bodies + (p - first_extra);
    let mut l = DMatrix::zeros(rows, p);
    for (b, s) in scale.iter().enumerate() {
        for k in 0..PARAMETERS_PER_BODY {
            let mut unit = [0.0; PARAMETERS_PER_BODY];
            unit[k] = 1.0;
            let j = physical::pseudo_inertia(&unit);
            let col = PARAMETERS_PER_BODY * b + k;
            for (e, v) in j.iter().enumerate() {
                l[(16 * b + e, col)] = v / (s * d[col]);
            }
        }
    }
    for k in first_extra..p {
        l[(16 * bodies + k - first_extra, k)] = 1.0 / d[k];
    }
    // The projection onto the consistent set: eigenvalues of each (scaled) J at least
    // 10⁻⁹ (strictly physical), extras at least 0.
    let floor = 1e-9;
    let project = |v: &DVector<f64>| -> DVector<f64> {
        let mut z = v.clone();
        for b in 0..bodies {
            let j = Matrix4::from_column_slice(&v.as_slice()[16 * b..16 * b + 16]);
            let pj = physical::project(&j, floor);
            z.rows_mut(16 * b, 16).copy_from_slice(pj.as_slice());
        }
        for k in 16 * bodies..rows {
            z[k] = z[k].max(0.0);
        }
        z
    };
    // ADMM (Boyd et al., "Distributed optimization and statistical learning via the
    // alternating direction method of multipliers", 2011, §3.1, §3.4.1 for ρ).
    let pull = weights * mu;
    let rtr = r.transpose() * &r + DMatrix::from_diagonal(&pull);
    let rtc = r.transpose() * &c + x0.component_mul(&pull);
    let ltl = l.transpose() * &l;
    let mut rho = 1.0;
    let mut factor = (&rtr + &ltl * rho).cholesky().ok_or(FitError::Singular)?;
    // From the OLS solution: the directions the data cannot see start (and, with the
    // small pull, stay) where the base put them, at the prior.
    let mut z = project(&(&l * start));
    let mut u = DVector::zeros(rows);
    let mut x = start.clone();
    let mut iterations = 0;
    while iterations < options.iterations {
        iterations += 1;
        x = factor.solve(&(&rtc + l.transpose() * (&z - &u) * rho));
        let lx = &l * &x;
        let z_old = z;
        z = project(&(&lx + &u));
        let primal = &lx - &z;
        u += &primal;
        let dual = (l.transpose() * (&z - &z_old)) * rho;
        let (rn, sn) = (primal.norm(), dual.norm());
        let eps_p = 1e-10 * (rows as f64).sqrt() + 1e-9 * lx.norm().max(z.norm());
        let eps_d = 1e-10 * (p as f64).sqrt() + 1e-9 * (l.transpose() * &u * rho).norm();
        if rn <= eps_p && sn <= eps_d {
            break;
        }
        let change = if rn > 10.0 * sn {
            2.0
        } else if sn > 10.0 * rn {
            0.5
        } else {
            1.0
        };
        if change != 1.0 {
            rho *= change;
            u /= change;
            factor = (&rtr + &ltl * rho).cholesky().ok_or(FitError::Singular)?;
        }
    }
    // The estimate from the projected side, so that it is consistent exactly.
    for (b, s) in scale.iter().enumerate() {
        let j = Matrix4::from_column_slice(&z.as_slice()[16 * b..16 * b + 16]) * *s;
        let body = physical::from_pseudo_inertia(&j);
        for (k, v) in body.iter().enumerate() {
            let col = PARAMETERS_PER_BODY * b + k;
            x[col] = v * d[col];
        }
    }
    for k in first_extra..p {
        x[k] = z[16 * bodies + k - first_extra] * d[k];
    }
    Ok((x, iterations))
}
