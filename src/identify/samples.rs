//! The samples a fit reads from a [`Record`]: `q`, `q̇`, `q̈` and the motor torque in
//! the model's angle convention, decimated, with each joint's rows flagged where the
//! joint moves too slowly for its friction to be known.
//!
//! - **Filtering.** The angles are filtered without delay
//!   ([`Lowpass::zero_phase`](super::signal::Lowpass::zero_phase)) and differentiated
//!   twice by central differences; the motor torques go through the **same** filter
//!   ("parallel filtering", Gautier & Khalil 1990s: both sides of `τ = Y·π` see the
//!   filter's small attenuation alike, and the current noise above the band is
//!   removed from the torque as from the angles). The whole record is filtered before
//!   a phase is chosen, so a phase's ends are not filter edges.
//! - **Cut-off.** Given, or from the band of the desired angles ([`band`]): the
//!   highest frequency whose Hann-windowed spectral line is at least 1 % of the
//!   largest, through [`cutoff_for_band`].
//! - **Velocity reversals.** Near `q̇ = 0` a joint's friction is stiction, which no
//!   regressor column describes (the torque there is whatever the drive applies, up
//!   to the breakaway), and the sign of the Coulomb column flips. A joint that
//!   sticks stops abruptly, and the coupling torques of that stop reach every other
//!   joint; the filter spreads all of it over about one period of its cut-off. So a
//!   joint's row is left out where `|q̇| < reversal_band`
//!   ([`SampleOptions::reversal_band`]), and **every** row of a sample within
//!   [`SampleOptions::reversal_window`] of a reversal of **any** joint.
//!
//! ```
//! use semdyn::identify::samples::band;
//! // 0.1 Hz and 0.4 Hz harmonics over 20 s at 1 kHz: the band ends at 0.4 Hz.
//! let x: Vec<f64> = (0..20_000)
//!     .map(|k| {
//!         let t = k as f64 * 1e-3;
//!         (0.2 * std::f64::consts::PI * t).sin() + 0.1 * (0.8 * std::f64::consts::PI * t).cos()
//!     })
//!     .collect();
//! assert!((band(&x, 1e-3) - 0.4).abs() < 0.06);
//! ```

use std::f64::consts::PI;

use super::record::Record;
use super::signal::{Lowpass, SignalError, cutoff_for_band, derivative};
use crate::youbot::JOINT_COUNT;
use crate::youbot::angles::{
    AngleError, CandleOffsets, JointTorques, ModelAngles, Raw, RawAngles, Store,
};

/// How samples are taken from a record.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleOptions {
    /// The low-pass cut-off \[Hz\]; `None`: from the desired angles' band.
    pub cutoff: Option<f64>,
    /// Every how many filtered samples one is kept (the filter has removed what
    /// this would alias).
    pub decimate: usize,
    /// The phase whose rows are used; `None`: `track` when the record has it, else
    /// every row.
    pub phase: Option<String>,
    /// Below this `|q̇|` \[rad/s\] a joint's row is left out (see the
    /// [module docs](self)).
    pub reversal_band: f64,
    /// Every row this long \[s\] before and after a reversal of any joint is left out
    /// too; `None`: one and a half periods of the cut-off.
    pub reversal_window: Option<f64>,
    /// The model's angle convention.
    pub angles: ModelAngles,
    /// The raw angles of the candle (between raw and store angles).
    pub offsets: CandleOffsets,
}

impl Default for SampleOptions {
    /// The cut-off from the band, every 10th sample (100 Hz from a 1 kHz record), the
    /// `track` phase, a 0.05 rad/s reversal band (2.5 times the emulated arm's
    /// 0.02 rad/s stick velocity) and a window of 1.5 cut-off periods, store angles,
    /// the quick-reference candle.
    fn default() -> Self {
        SampleOptions {
            cutoff: None,
            decimate: 10,
            phase: None,
            reversal_band: 0.05,
            reversal_window: None,
            angles: ModelAngles::Store,
            offsets: CandleOffsets::quick_reference(),
        }
    }
}

/// Why samples could not be taken.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SampleError {
    /// The filter refused the cut-off or the record's period.
    #[error(transparent)]
    Signal(#[from] SignalError),
    /// The chosen phase has no rows.
    #[error("the record has no rows in phase {0:?}")]
    NoRows(String),
    /// A value that is not finite after filtering.
    #[error("sample {sample}: {source}")]
    Angle {
        /// The record's row.
        sample: usize,
        /// Which joint and value.
        source: AngleError,
    },
    /// A decimation of zero.
    #[error("the decimation must be at least 1")]
    Decimate,
}

/// The samples of a fit (see the [module docs](self)), in the model's convention.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// Joint angles \[rad\].
    pub q: Vec<[f64; JOINT_COUNT]>,
    /// Joint velocities \[rad/s\].
    pub qd: Vec<[f64; JOINT_COUNT]>,
    /// Joint accelerations \[rad/s²\].
    pub qdd: Vec<[f64; JOINT_COUNT]>,
    /// Motor torques `I·kt·N` \[N·m\], filtered as the angles.
    pub tau: Vec<[f64; JOINT_COUNT]>,
    /// The motor torques as read, unfiltered: what a prediction is scored against.
    pub tau_read: Vec<[f64; JOINT_COUNT]>,
    /// `sign(q̇)` filtered as the torques: the Coulomb column. The motor torque steps
    /// at a reversal (friction changes sign); filtered, the step is spread over the
    /// filter's window, and the regressor's column must be spread alike.
    pub coulomb: Vec<[f64; JOINT_COUNT]>,
    /// Whether a joint's row is used: it moves faster than the reversal band.
    pub moving: Vec<[bool; JOINT_COUNT]>,
    /// The record's rows the samples are from.
    pub rows: Vec<usize>,
    /// The cut-off used \[Hz\].
    pub cutoff: f64,
    /// The desired angles' band \[Hz\] (0 when the cut-off was given).
    pub band: f64,
}

impl Samples {
    /// The samples of `record` (see the [module docs](self)).
    ///
    /// # Errors
    /// [`SampleError`] for a refused cut-off, an empty phase, a zero decimation or
    /// values that do not stay finite.
    pub fn of(record: &Record, options: &SampleOptions) -> Result<Samples, SampleError> {
        if options.decimate == 0 {
            return Err(SampleError::Decimate);
        }
        let dt = record.dt();
        let rows: Vec<usize> = match &options.phase {
            Some(phase) => record.rows_in(phase),
            None => {
                let track = record.rows_in("track");
                if track.is_empty() {
                    (0..record.len()).collect()
                } else {
                    track
                }
            }
        };
        if rows.is_empty() {
            return Err(SampleError::NoRows(
                options.phase.clone().unwrap_or_else(|| "track".into()),
            ));
        }
        let (band, cutoff) = match options.cutoff {
            Some(c) => (0.0, c),
            None => {
                let f = (0..JOINT_COUNT)
                    .map(|j| {
                        let x: Vec<f64> = rows.iter().map(|&r| record.desired(j)[r]).collect();
                        band(&x, dt)
                    })
                    .fold(0.0, f64::max);
                (f, cutoff_for_band(f, dt))
            }
        };
        let filter = Lowpass::new(cutoff, dt)?;
        let mut q = Vec::with_capacity(JOINT_COUNT);
        let mut qd = Vec::with_capacity(JOINT_COUNT);
        let mut qdd = Vec::with_capacity(JOINT_COUNT);
        let mut tau = Vec::with_capacity(JOINT_COUNT);
        let mut tau_read = Vec::with_capacity(JOINT_COUNT);
        let mut coulomb = Vec::with_capacity(JOINT_COUNT);
        for j in 0..JOINT_COUNT {
            let angle = filter.zero_phase(record.angles(j));
            let rate = derivative(&angle, dt);
            let signs: Vec<f64> = rate.iter().map(|v| sign(*v)).collect();
            coulomb.push(filter.zero_phase(&signs));
            qdd.push(derivative(&rate, dt));
            qd.push(rate);
            q.push(angle);
            let read = record.motor_torque(j);
            tau.push(filter.zero_phase(&read));
            tau_read.push(read);
        }
        let window = options.reversal_window.unwrap_or(1.5 / cutoff).max(0.0);
        let reach = (window / dt).round() as usize;
        let near: Vec<Vec<bool>> = qd.iter().map(|v| near_reversal(v, reach)).collect();
        let kept: Vec<usize> = rows.iter().copied().step_by(options.decimate).collect();
        let mut out = Samples {
            q: Vec::with_capacity(kept.len()),
            qd: Vec::with_capacity(kept.len()),
            qdd: Vec::with_capacity(kept.len()),
            tau: Vec::with_capacity(kept.len()),
            tau_read: Vec::with_capacity(kept.len()),
            coulomb: Vec::with_capacity(kept.len()),
            moving: Vec::with_capacity(kept.len()),
            rows: kept.clone(),
            cutoff,
            band,
        };
        let at =
            |x: &[Vec<f64>], r: usize| -> [f64; JOINT_COUNT] { core::array::from_fn(|j| x[j][r]) };
        for &r in &kept {
            let sample = |source| SampleError::Angle { sample: r, source };
            let raw_q = RawAngles::try_new(at(&q, r)).map_err(sample)?;
            let raw_qd = JointTorques::<Raw>::try_new(at(&qd, r)).map_err(sample)?;
            let raw_qdd = JointTorques::<Raw>::try_new(at(&qdd, r)).map_err(sample)?;
            let raw_tau = JointTorques::<Raw>::try_new(at(&tau, r)).map_err(sample)?;
            let raw_read = JointTorques::<Raw>::try_new(at(&tau_read, r)).map_err(sample)?;
            let raw_sign = JointTorques::<Raw>::try_new(at(&coulomb, r)).map_err(sample)?;
            // Velocities, accelerations and torques change direction alike between
            // conventions (no offsets): the torque vector type carries all three.
            let (mq, [mqd, mqdd, mtau, mread, msign]) = match options.angles {
                ModelAngles::Raw => (
                    *raw_q.as_array(),
                    [raw_qd, raw_qdd, raw_tau, raw_read, raw_sign].map(|v| *v.as_array()),
                ),
                ModelAngles::Store => (
                    *raw_q.convert::<Store>(&options.offsets).as_array(),
                    [raw_qd, raw_qdd, raw_tau, raw_read, raw_sign]
                        .map(|v| *v.to_store().as_array()),
                ),
            };
            let reversing = near.iter().any(|n| n[r]);
            out.moving.push(core::array::from_fn(|j| {
                mqd[j].abs() >= options.reversal_band && !reversing
            }));
            out.q.push(mq);
            out.qd.push(mqd);
            out.qdd.push(mqdd);
            out.tau.push(mtau);
            out.tau_read.push(mread);
            out.coulomb.push(msign);
        }
        Ok(out)
    }

    /// How many samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.q.len()
    }

    /// Whether there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }
}

/// Whether each sample is within `reach` samples of a sign change of `v`.
fn near_reversal(v: &[f64], reach: usize) -> Vec<bool> {
    let n = v.len();
    let mut near = vec![false; n];
    for k in 1..n {
        if v[k] * v[k - 1] < 0.0 || (v[k] == 0.0) != (v[k - 1] == 0.0) {
            let (a, b) = (k.saturating_sub(reach), (k + reach).min(n - 1));
            near[a..=b].iter_mut().for_each(|x| *x = true);
        }
    }
    near
}

/// `sign(x)`, 0 at 0.
pub(crate) fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The band of `x`, sampled `dt` apart \[Hz\]: the highest frequency whose spectral
/// line (Hann window, mean removed) is at least 1 % of the largest line, searched up
/// to a fiftieth of the sampling rate; 0 for a constant signal.
#[must_use]
pub fn band(x: &[f64], dt: f64) -> f64 {
    let n = x.len();
    if n < 4 || dt.is_nan() || dt <= 0.0 {
        return 0.0;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let windowed: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let w = 0.5 - 0.5 * (2.0 * PI * k as f64 / (n - 1) as f64).cos();
            w * (v - mean)
        })
        .collect();
    let span = n as f64 * dt;
    let top_bin = ((0.02 / dt) * span).floor() as usize;
    // Goertzel per bin: the magnitude of the DFT at bin k.
    let lines: Vec<f64> = (1..=top_bin.max(1))
        .map(|k| {
            let c = 2.0 * (2.0 * PI * k as f64 / n as f64).cos();
            let (mut s1, mut s2) = (0.0, 0.0);
            for v in &windowed {
                let s = v + c * s1 - s2;
                s2 = s1;
                s1 = s;
            }
            (s1 * s1 + s2 * s2 - c * s1 * s2).max(0.0).sqrt()
        })
        .collect();
    let top = lines.iter().copied().fold(0.0, f64::max);
    if top.is_nan() || top <= 1e-12 {
        return 0.0;
    }
    lines
        .iter()
        .rposition(|&l| l >= 0.01 * top)
        .map_or(0.0, |k| (k + 1) as f64 / span)
}
