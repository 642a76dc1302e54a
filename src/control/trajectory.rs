//! Desired joint trajectories for tracking: a [`Sine`] per joint within the joint's
//! limits, [`Step`] set-points for tuning, and a finite [`Fourier`] series for
//! excitation. Each gives `q`, `q̇` and `q̈` at any time in closed form, into slices the
//! caller owns (no allocation in a control cycle). Angles in rad (m for a prismatic
//! joint), time in s.
//!
//! ```
//! use semdyn::control::trajectory::{Sine, Trajectory};
//! // One joint between −1 and 2 rad, at most 1 rad/s, a 10 s period, 0.5 rad margin,
//! // centred on 0.5 rad: the amplitude is what the limits and the velocity allow.
//! let s = Sine::within(&[(-1.0, 2.0, 1.0)], &[0.5], 10.0, 0.5)?;
//! assert!((s.amplitude(0) - 1.0).abs() < 1e-12);
//! let (mut q, mut qd, mut qdd) = ([0.0], [0.0], [0.0]);
//! s.sample(2.5, &mut q, &mut qd, &mut qdd);
//! assert!((q[0] - 1.5).abs() < 1e-12 && qd[0].abs() < 1e-12);
//! # Ok::<(), semdyn::control::trajectory::TrajectoryError>(())
//! ```

use core::f64::consts::TAU;

/// Why a trajectory cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TrajectoryError {
    /// The vectors given have different lengths.
    #[error("{what} has {found} entries for {expected} joints")]
    Length {
        /// Which vector.
        what: &'static str,
        /// The joints.
        expected: usize,
        /// Its entries.
        found: usize,
    },
    /// A period, margin or frequency that is not a positive finite number.
    #[error("the {what} {value} is not a positive finite number")]
    NotPositive {
        /// What.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A joint's centre is not inside its limits less the margin: no amplitude fits.
    #[error(
        "joint {joint}: the centre {centre} rad is not inside [{lower}, {upper}] rad (the limits less the margin)"
    )]
    NoRoom {
        /// The joint (index).
        joint: usize,
        /// The centre asked for.
        centre: f64,
        /// The lower limit plus the margin.
        lower: f64,
        /// The upper limit less the margin.
        upper: f64,
    },
    /// A time that is not finite.
    #[error("the time {0} s is not finite")]
    Time(f64),
    /// A value that is not finite.
    #[error("{what} of joint {joint} is not finite")]
    NotFinite {
        /// What.
        what: &'static str,
        /// The joint.
        joint: usize,
    },
}

/// A desired trajectory of `joints()` joints.
pub trait Trajectory {
    /// The number of joints.
    fn joints(&self) -> usize;

    /// Writes the desired position, velocity and acceleration at time `t` (s) into
    /// the slices, each of [`joints`](Self::joints) entries.
    ///
    /// # Panics
    /// When a slice has another length (a programming error of the caller).
    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]);
}

fn positive(what: &'static str, value: f64) -> Result<f64, TrajectoryError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(TrajectoryError::NotPositive { what, value })
    }
}

fn length(what: &'static str, expected: usize, found: usize) -> Result<(), TrajectoryError> {
    if expected == found {
        Ok(())
    } else {
        Err(TrajectoryError::Length {
            what,
            expected,
            found,
        })
    }
}

fn finite(what: &'static str, v: &[f64]) -> Result<(), TrajectoryError> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(joint) => Err(TrajectoryError::NotFinite { what, joint }),
    }
}

/// `q_i(t) = δ_i + A_i·sin(ω·t)` per joint (the seed thesis's eq. 3.52), one period
/// `T = 2π/ω` for all joints.
#[derive(Clone, Debug, PartialEq)]
pub struct Sine {
    offset: Vec<f64>,
    amplitude: Vec<f64>,
    omega: f64,
}

impl Sine {
    /// A sine of the given offsets (δ), amplitudes (A) and period (s).
    ///
    /// # Errors
    /// [`TrajectoryError`] on lengths that differ, a period that is not positive, or a
    /// value that is not finite.
    pub fn new(offset: &[f64], amplitude: &[f64], period: f64) -> Result<Sine, TrajectoryError> {
        length("the amplitude", offset.len(), amplitude.len())?;
        finite("the offset", offset)?;
        finite("the amplitude", amplitude)?;
        Ok(Sine {
            offset: offset.to_vec(),
            amplitude: amplitude.to_vec(),
            omega: TAU / positive("period", period)?,
        })
    }

    /// The largest sine about `centre` that keeps each joint `margin` inside its
    /// limits `(lower, upper, velocity)` and within its velocity limit: `A = min(centre
    /// − lower − margin, upper − margin − centre, v_max/ω)` (the velocity peak of
    /// `A·sin(ωt)` is `A·ω`, eqs. 3.53–3.55 of the thesis).
    ///
    /// # Errors
    /// [`TrajectoryError::NoRoom`] when a centre is not inside its limits less the
    /// margin; as [`new`](Self::new) otherwise.
    pub fn within(
        limits: &[(f64, f64, f64)],
        centre: &[f64],
        period: f64,
        margin: f64,
    ) -> Result<Sine, TrajectoryError> {
        length("the centre", limits.len(), centre.len())?;
        let omega = TAU / positive("period", period)?;
        if !(margin.is_finite() && margin >= 0.0) {
            return Err(TrajectoryError::NotPositive {
                what: "margin",
                value: margin,
            });
        }
        let mut amplitude = Vec::with_capacity(limits.len());
        for (joint, (&(lo, hi, v), &c)) in limits.iter().zip(centre).enumerate() {
            let (lower, upper) = (lo + margin, hi - margin);
            if !(c > lower && c < upper) {
                return Err(TrajectoryError::NoRoom {
                    joint,
                    centre: c,
                    lower,
                    upper,
                });
            }
            let speed = positive("velocity limit", v)? / omega;
            amplitude.push((c - lower).min(upper - c).min(speed));
        }
        Sine::new(centre, &amplitude, period)
    }

    /// Joint `j`'s amplitude (rad).
    pub fn amplitude(&self, j: usize) -> f64 {
        self.amplitude[j]
    }

    /// The period (s).
    pub fn period(&self) -> f64 {
        TAU / self.omega
    }
}

impl Trajectory for Sine {
    fn joints(&self) -> usize {
        self.offset.len()
    }

    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        for j in 0..self.offset.len() {
            let a = self.amplitude[j];
            q[j] = self.offset[j] + a * s;
            qd[j] = a * w * c;
            qdd[j] = -a * w * w * s;
        }
    }
}

/// Set-points held, then switched at once (for tuning: the thesis's appendix D
/// procedure): `from` before `at` seconds, `to` after; velocity and acceleration zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    from: Vec<f64>,
    to: Vec<f64>,
    at: f64,
}

impl Step {
    /// A step from `from` to `to` at `at` seconds.
    ///
    /// # Errors
    /// [`TrajectoryError`] on lengths that differ or values that are not finite.
    pub fn new(from: &[f64], to: &[f64], at: f64) -> Result<Step, TrajectoryError> {
        length("the target", from.len(), to.len())?;
        finite("the start", from)?;
        finite("the target", to)?;
        if !at.is_finite() {
            return Err(TrajectoryError::Time(at));
        }
        Ok(Step {
            from: from.to_vec(),
            to: to.to_vec(),
            at,
        })
    }
}

impl Trajectory for Step {
    fn joints(&self) -> usize {
        self.from.len()
    }

    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        let target = if t < self.at { &self.from } else { &self.to };
        q.copy_from_slice(target);
        qd.fill(0.0);
        qdd.fill(0.0);
    }
}

/// A finite Fourier series per joint (Swevers et al., "Optimal robot excitation and
/// identification", IEEE Trans. Robotics and Automation 13(5), 1997; the thesis's
/// eq. 3.37): `q_i(t) = q_i0 + Σ_{l=1..N} a_il/(ω_f·l)·sin(ω_f·l·t) − b_il/(ω_f·l)·cos(ω_f·l·t)`,
/// so that `q̇_i = Σ a_il·cos(ω_f·l·t) + b_il·sin(ω_f·l·t)` and
/// `q̈_i = Σ ω_f·l·(b_il·cos(ω_f·l·t) − a_il·sin(ω_f·l·t))`.
#[derive(Clone, Debug, PartialEq)]
pub struct Fourier {
    omega: f64,
    q0: Vec<f64>,
    /// `a[i][l−1]`.
    a: Vec<Vec<f64>>,
    /// `b[i][l−1]`.
    b: Vec<Vec<f64>>,
}

impl Fourier {
    /// A series with base frequency `omega_f` (rad/s), offsets `q0` and per joint the
    /// coefficients `a[i]`, `b[i]` of its harmonics 1..=N (every joint the same N).
    ///
    /// # Errors
    /// [`TrajectoryError`] on lengths that differ, a frequency that is not positive,
    /// or values that are not finite.
    pub fn new(
        omega_f: f64,
        q0: &[f64],
        a: &[Vec<f64>],
        b: &[Vec<f64>],
    ) -> Result<Fourier, TrajectoryError> {
        let omega = positive("base frequency", omega_f)?;
        length("a", q0.len(), a.len())?;
        length("b", q0.len(), b.len())?;
        finite("q0", q0)?;
        let harmonics = a.first().map_or(0, Vec::len);
        for (i, (ai, bi)) in a.iter().zip(b).enumerate() {
            length("a joint's harmonics", harmonics, ai.len())?;
            length("b joint's harmonics", harmonics, bi.len())?;
            if ai.iter().chain(bi).any(|x| !x.is_finite()) {
                return Err(TrajectoryError::NotFinite {
                    what: "a coefficient",
                    joint: i,
                });
            }
        }
        Ok(Fourier {
            omega,
            q0: q0.to_vec(),
            a: a.to_vec(),
            b: b.to_vec(),
        })
    }

    /// The period `2π/ω_f` (s).
    pub fn period(&self) -> f64 {
        TAU / self.omega
    }

    /// The base frequency ω_f \[rad/s\], the offsets `q_i0` and the coefficients
    /// `a[i][l−1]`, `b[i][l−1]`.
    #[must_use]
    pub fn parts(&self) -> (f64, &[f64], &[Vec<f64>], &[Vec<f64>]) {
        (self.omega, &self.q0, &self.a, &self.b)
    }

    /// Per joint, bounds on `|q − q0|`, `|q̇|` and `|q̈|` over all time: each harmonic
    /// `a·sin + b·cos` peaks at `√(a² + b²)`, so the sums of the peaks bound the
    /// series (reached when the harmonics' peaks coincide).
    pub fn bounds(&self, joint: usize) -> (f64, f64, f64) {
        let (mut p, mut v, mut acc) = (0.0, 0.0, 0.0);
        for (l, (a, b)) in self.a[joint].iter().zip(&self.b[joint]).enumerate() {
            let w = self.omega * (l + 1) as f64;
            let peak = a.hypot(*b);
            p += peak / w;
            v += peak;
            acc += peak * w;
        }
        (p, v, acc)
    }
}

impl Trajectory for Fourier {
    fn joints(&self) -> usize {
        self.q0.len()
    }

    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        for i in 0..self.q0.len() {
            let (mut p, mut v, mut acc) = (self.q0[i], 0.0, 0.0);
            for (l, (a, b)) in self.a[i].iter().zip(&self.b[i]).enumerate() {
                let w = self.omega * (l + 1) as f64;
                let (s, c) = (w * t).sin_cos();
                p += (a * s - b * c) / w;
                v += a * c + b * s;
                acc += w * (b * c - a * s);
            }
            q[i] = p;
            qd[i] = v;
            qdd[i] = acc;
        }
    }
}
