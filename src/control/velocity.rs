//! Joint velocities estimated from measured positions, one sample per control cycle:
//! the seed thesis's moving average of finite differences (window 10, its §4.1), a
//! first-order low-pass of the differences, and an alpha–beta observer on position
//! (the steady-state Kalman filter of a constant-velocity model: Kalata, "The
//! tracking index", IEEE Trans. Aerospace and Electronic Systems 20(2), 1984).
//! Each keeps its state in buffers made once; [`VelocityEstimator::update`] does not
//! allocate.
//!
//! ```
//! use semdyn::control::velocity::{Estimator, VelocityEstimator};
//! let mut e = VelocityEstimator::new(Estimator::MovingAverage { window: 10 }, 1, 1e-3)?;
//! let mut v = [0.0];
//! for k in 0..20 {
//!     e.update(&[0.5 * k as f64 * 1e-3], &mut v); // a ramp at 0.5 rad/s
//! }
//! assert!((v[0] - 0.5).abs() < 1e-9);
//! # Ok::<(), semdyn::control::GainsError>(())
//! ```

use super::error::GainsError;

/// Which estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Estimator {
    /// The mean of the last `window` finite differences: `(q_k − q_{k−N})/(N·Δt)`,
    /// a delay of `(N − 1)/2` cycles, the noise of one difference divided by `N`.
    MovingAverage {
        /// `N` (the thesis: 10).
        window: usize,
    },
    /// A first-order low-pass of the finite differences with cut-off `hz`:
    /// `v ← v + α·(Δq/Δt − v)`, `α = Δt/(Δt + 1/(2π·f_c))`.
    LowPass {
        /// The cut-off frequency (Hz).
        hz: f64,
    },
    /// An alpha–beta observer: predicts `q + v·Δt`, corrects by `α` of the residual
    /// in position and `β/Δt` of it in velocity.
    AlphaBeta {
        /// `α ∈ (0, 1)`.
        alpha: f64,
        /// `β ∈ (0, 2)`, with `4 − 2α − β > 0` for stability.
        beta: f64,
    },
}

/// A velocity estimator of several joints.
#[derive(Clone, Debug, PartialEq)]
pub struct VelocityEstimator {
    kind: Estimator,
    dt: f64,
    /// The last positions (a ring of `window + 1` per joint for the moving average,
    /// one per joint otherwise).
    history: Vec<f64>,
    /// The estimates (and the position estimates of the alpha–beta observer).
    velocity: Vec<f64>,
    position: Vec<f64>,
    samples: usize,
    joints: usize,
}

impl VelocityEstimator {
    /// An estimator of `joints` joints sampled every `dt` seconds.
    ///
    /// # Errors
    /// [`GainsError::Limit`] for a window of 0, a cut-off or `dt` that is not
    /// positive, or alpha–beta gains outside their stable range.
    pub fn new(kind: Estimator, joints: usize, dt: f64) -> Result<VelocityEstimator, GainsError> {
        let bad = |which, value| GainsError::Limit {
            joint: 0,
            which,
            value,
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(bad("period", dt));
        }
        let rows = match kind {
            Estimator::MovingAverage { window: 0 } => {
                return Err(bad("window", 0.0));
            }
            Estimator::MovingAverage { window } => window + 1,
            Estimator::LowPass { hz } if !(hz.is_finite() && hz > 0.0) => {
                return Err(bad("cut-off", hz));
            }
            Estimator::AlphaBeta { alpha, beta }
                if !(alpha > 0.0
                    && alpha < 1.0
                    && beta > 0.0
                    && beta < 2.0
                    && 4.0 - 2.0 * alpha - beta > 0.0) =>
            {
                return Err(bad("alpha-beta gains", alpha));
            }
            _ => 1,
        };
        Ok(VelocityEstimator {
            kind,
            dt,
            history: vec![0.0; rows * joints],
            velocity: vec![0.0; joints],
            position: vec![0.0; joints],
            samples: 0,
            joints,
        })
    }

    /// Takes this cycle's measured positions and writes the velocity estimates. The
    /// first sample gives zero velocity; the moving average averages over the samples
    /// it has until its window is full.
    ///
    /// # Panics
    /// When a slice has another length than the joints (a programming error).
    pub fn update(&mut self, q: &[f64], velocity: &mut [f64]) {
        let n = self.joints;
        assert!(
            q.len() == n && velocity.len() == n,
            "the estimator has {n} joints"
        );
        let dt = self.dt;
        match self.kind {
            Estimator::MovingAverage { window } => {
                let rows = window + 1;
                let at = self.samples % rows;
                self.history[at * n..(at + 1) * n].copy_from_slice(q);
                let span = self.samples.min(window);
                let oldest = (self.samples - span) % rows;
                let old = &self.history[oldest * n..(oldest + 1) * n];
                for ((v, now), then) in self.velocity.iter_mut().zip(q).zip(old) {
                    *v = if span == 0 {
                        0.0
                    } else {
                        (now - then) / (span as f64 * dt)
                    };
                }
            }
            Estimator::LowPass { hz } => {
                let alpha = dt / (dt + 1.0 / (core::f64::consts::TAU * hz));
                let first = self.samples == 0;
                for ((v, last), now) in self.velocity.iter_mut().zip(&mut self.history).zip(q) {
                    if !first {
                        *v += alpha * ((now - *last) / dt - *v);
                    }
                    *last = *now;
                }
            }
            Estimator::AlphaBeta { alpha, beta } => {
                let first = self.samples == 0;
                for ((p, v), now) in self.position.iter_mut().zip(&mut self.velocity).zip(q) {
                    if first {
                        *p = *now;
                        continue;
                    }
                    let predicted = *p + *v * dt;
                    let r = now - predicted;
                    *p = predicted + alpha * r;
                    *v += beta / dt * r;
                }
            }
        }
        self.samples += 1;
        velocity.copy_from_slice(&self.velocity);
    }
}
