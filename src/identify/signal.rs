//! The signals identification needs from a recorded run: the angles filtered without
//! delay and differentiated twice.
//!
//! **The filter** is a second-order Butterworth low-pass (bilinear transform with the
//! cut-off prewarped), run forwards and then backwards over the record ("zero-phase"
//! filtering, Gustafsson, "Determining the initial states in forward-backward
//! filtering", IEEE Trans. Signal Processing 44(4), 1996). The passes cancel each
//! other's phase, so the filtered angles lie on the measured ones in time, and the
//! magnitude response is the filter's squared: −6 dB at the cut-off, −80 dB per
//! decade above it. Each pass starts in the filter's steady state for its first
//! sample, and the record is extended at both ends by its point reflection (`2·x₀ −
//! x_k`, which continues a ramp as a ramp), long enough for the start's transient to
//! decay by e⁻²⁰ (`20/(ζ·ω_c)`, ζ = 1/√2), so the ends neither ring nor lag.
//!
//! **The derivatives** are central differences of the filtered signal (one-sided at
//! the ends), the second from the first. Differencing amplifies noise in proportion
//! to frequency; the low-pass before it is what keeps q̈ usable.
//!
//! **The cut-off** is chosen from the trajectory's band ([`cutoff_for_band`]): an
//! excitation of known highest harmonic `f_max` carries nothing above it but noise.
//!
//! ```
//! use semdyn::identify::signal::{Lowpass, derivative};
//! // A 0.5 Hz sine sampled at 1 kHz with ±1e-4 of alternating noise.
//! let dt = 1e-3;
//! let x: Vec<f64> = (0..4000)
//!     .map(|k| (std::f64::consts::TAU * 0.5 * k as f64 * dt).sin() + if k % 2 == 0 { 1e-4 } else { -1e-4 })
//!     .collect();
//! let smooth = Lowpass::new(5.0, dt)?.zero_phase(&x);
//! let v = derivative(&smooth, dt);
//! // No delay: the filtered sine and its rate lie on the clean ones.
//! let k = 2000;
//! let t = k as f64 * dt;
//! assert!((smooth[k] - (std::f64::consts::TAU * 0.5 * t).sin()).abs() < 1e-3);
//! assert!((v[k] - std::f64::consts::PI * (std::f64::consts::TAU * 0.5 * t).cos()).abs() < 1e-2);
//! # Ok::<(), semdyn::identify::signal::SignalError>(())
//! ```

use core::f64::consts::{PI, SQRT_2};

/// Why a filter cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SignalError {
    /// A cut-off that is not a positive frequency below the Nyquist frequency.
    #[error("the cut-off {cutoff} Hz is not between 0 and the Nyquist frequency {nyquist} Hz")]
    Cutoff {
        /// The cut-off asked for \[Hz\].
        cutoff: f64,
        /// Half the sampling rate \[Hz\].
        nyquist: f64,
    },
    /// A sampling period that is not a positive number.
    #[error("the sampling period {0} s is not a positive number")]
    Period(f64),
}

/// A second-order Butterworth low-pass (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lowpass {
    b: [f64; 3],
    /// `a₁`, `a₂` (`a₀ = 1`).
    a: [f64; 2],
    /// The samples of the end extension (see the [module docs](self)).
    pad: usize,
}

impl Lowpass {
    /// The filter of cut-off `cutoff` Hz for samples `dt` seconds apart.
    ///
    /// # Errors
    /// [`SignalError`] for a period that is not positive or a cut-off that is not
    /// between 0 and the Nyquist frequency.
    pub fn new(cutoff: f64, dt: f64) -> Result<Lowpass, SignalError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SignalError::Period(dt));
        }
        let nyquist = 0.5 / dt;
        if !(cutoff.is_finite() && cutoff > 0.0 && cutoff < nyquist) {
            return Err(SignalError::Cutoff { cutoff, nyquist });
        }
        // The bilinear transform of 1 / (s² + √2·s + 1) with the cut-off prewarped.
        let k = (PI * cutoff * dt).tan();
        let norm = 1.0 / (1.0 + SQRT_2 * k + k * k);
        let b0 = k * k * norm;
        // The poles' decay rate is ζ·ω_c with ζ = 1/√2: e⁻²⁰ over the extension.
        let pad = (20.0 * SQRT_2 / (2.0 * PI * cutoff * dt)).ceil() as usize;
        Ok(Lowpass {
            b: [b0, 2.0 * b0, b0],
            a: [
                2.0 * (k * k - 1.0) * norm,
                (1.0 - SQRT_2 * k + k * k) * norm,
            ],
            pad,
        })
    }

    /// One causal pass (direct form II transposed) from the steady state of the first
    /// sample.
    fn pass(&self, x: &mut [f64]) {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let Some(&first) = x.first() else {
            return;
        };
        // Steady state for a constant input `first` (the DC gain is 1).
        let mut z2 = (b2 - a2) * first;
        let mut z1 = (b1 - a1) * first + z2;
        for v in x.iter_mut() {
            let input = *v;
            let y = b0 * input + z1;
            z1 = b1 * input - a1 * y + z2;
            z2 = b2 * input - a2 * y;
            *v = y;
        }
    }

    /// `x` filtered forwards and backwards (see the [module docs](self)); as long as
    /// `x`. A record shorter than two samples comes back as it is.
    #[must_use]
    pub fn zero_phase(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        if n < 2 {
            return x.to_vec();
        }
        let pad = self.pad.min(n - 1);
        let (first, last) = (x[0], x[n - 1]);
        let mut y = Vec::with_capacity(n + 2 * pad);
        y.extend((1..=pad).rev().map(|k| 2.0 * first - x[k]));
        y.extend_from_slice(x);
        y.extend((1..=pad).map(|k| 2.0 * last - x[n - 1 - k]));
        self.pass(&mut y);
        y.reverse();
        self.pass(&mut y);
        y.reverse();
        y[pad..pad + n].to_vec()
    }
}

/// The derivative of samples `x`, `dt` apart: central differences inside, one-sided
/// at the ends; zeros for fewer than two samples.
#[must_use]
pub fn derivative(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let mut d = Vec::with_capacity(n);
    d.push((x[1] - x[0]) / dt);
    d.extend(x.windows(3).map(|w| (w[2] - w[0]) / (2.0 * dt)));
    d.push((x[n - 1] - x[n - 2]) / dt);
    d
}

/// The cut-off for an excitation whose highest harmonic is `f_max` Hz, sampled `dt`
/// apart: twenty times `f_max`, at least 1 Hz and at most a tenth of the sampling
/// rate. The band passes untouched (the two passes' gain at `f/f_c = 0.05` is
/// `1/(1 + 0.05⁴)`, 6·10⁻⁶ short of 1); what a rigid-body model cannot follow
/// (friction's step at a reversal, a sticking joint's stop) is spread over only
/// about one period of the cut-off, so little has to be left out around it; and the
/// current and encoder noise above the cut-off is removed.
///
/// ```
/// // The tracking excitation: harmonics of 0.1 Hz up to 0.45 Hz.
/// assert_eq!(semdyn::identify::signal::cutoff_for_band(0.45, 1e-3), 9.0);
/// ```
#[must_use]
pub fn cutoff_for_band(f_max: f64, dt: f64) -> f64 {
    (20.0 * f_max).clamp(1.0, 0.1 / dt)
}
