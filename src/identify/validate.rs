//! A parameter vector scored on samples it was not fitted to: the RMS of predicted
//! minus measured torque per joint, in the band (against the filtered torque the fit
//! reads) and broadband (against the torque as read, noise and the drive's
//! high-frequency current included).
//!
//! ```
//! use nalgebra::{DMatrix, DVector};
//! use semdyn::identify::stack::Stack;
//! use semdyn::identify::validate::band_rms;
//! // Two rows of joint 0: residuals 0.1 and −0.1.
//! let stack = Stack {
//!     w: DMatrix::from_row_slice(2, 1, &[1.0, 2.0]),
//!     y: DVector::from_vec(vec![0.9, 2.1]),
//!     joint: vec![0, 0],
//!     sample: vec![0, 1],
//! };
//! let rms = band_rms(&stack, &DVector::from_vec(vec![1.0]), 1);
//! assert!((rms[0] - 0.1).abs() < 1e-12);
//! ```

use nalgebra::DVector;

use super::samples::Samples;
use super::stack::Stack;

/// One joint's prediction error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointScore {
    /// RMS against the filtered torque \[N·m\].
    pub band: f64,
    /// RMS against the torque as read \[N·m\].
    pub broadband: f64,
    /// The rows scored.
    pub rows: usize,
}

/// Per-joint RMS of `w·pi − y` over `stack`'s rows, for `dof` joints (0 for a joint
/// without rows).
#[must_use]
pub fn band_rms(stack: &Stack, pi: &DVector<f64>, dof: usize) -> Vec<f64> {
    let predicted = &stack.w * pi;
    rms_by_joint(stack, dof, |r| predicted[r] - stack.y[r])
}

fn rms_by_joint(stack: &Stack, dof: usize, error: impl Fn(usize) -> f64) -> Vec<f64> {
    let mut sum = vec![0.0; dof];
    let mut count = vec![0usize; dof];
    for (r, &j) in stack.joint.iter().enumerate() {
        if j < dof {
            let e = error(r);
            sum[j] += e * e;
            count[j] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &c)| if c > 0 { (s / c as f64).sqrt() } else { 0.0 })
        .collect()
}

/// The scores of `pi` on `stack`, built from `samples`, for `dof` joints.
#[must_use]
pub fn score(stack: &Stack, samples: &Samples, pi: &DVector<f64>, dof: usize) -> Vec<JointScore> {
    let predicted = &stack.w * pi;
    let band = rms_by_joint(stack, dof, |r| predicted[r] - stack.y[r]);
    let broadband = rms_by_joint(stack, dof, |r| {
        predicted[r] - samples.tau_read[stack.sample[r]][stack.joint[r]]
    });
    (0..dof)
        .map(|j| JointScore {
            band: band[j],
            broadband: broadband[j],
            rows: stack.joint.iter().filter(|&&k| k == j).count(),
        })
        .collect()
}
