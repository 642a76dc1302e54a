//! Friction compensation: the torque added to a controller's so that the joint's own
//! friction does not become tracking error. The seed thesis's algorithm 1 (the sign of
//! the desired velocity, zero when the desired velocity is zero) and algorithm 2 (the
//! breakaway torque while the joint is stuck, the Coulomb torque once it moves, both
//! on that sign), with a viscous term on the desired velocity as an option.
//!
//! The thesis's listing of algorithm 2 assigns the Coulomb torque after the breakaway
//! one in every case, so as printed it never applies the breakaway torque; its text
//! says what is meant ("the static friction torque … makes the joint overcome the
//! static friction … once the joint is in motion, the kinetic friction torque is
//! applied"), and that is what [`Compensation::Breakaway`] does.
//!
//! ```
//! use semdyn::control::friction::{Compensation, FrictionCompensation};
//! let f = FrictionCompensation::youbot(Compensation::Breakaway, false);
//! let mut tau = [0.0; 5];
//! // Joint 4 asked to move up from rest: its breakaway torque; joint 5 asked to stay.
//! f.torque(&[0.0, 0.0, 0.0, 0.2, 0.0], &[0.0; 5], &mut tau)?;
//! assert_eq!(tau, [0.0, 0.0, 0.0, 0.300, 0.0]);
//! # Ok::<(), semdyn::control::GainsError>(())
//! ```

use super::error::GainsError;

/// Algorithm 1: `−1`, `0` or `1` as the desired velocity is negative, zero or
/// positive.
pub fn direction(desired_velocity: f64) -> f64 {
    if desired_velocity > 0.0 {
        1.0
    } else if desired_velocity < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Which friction is compensated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Compensation {
    /// None.
    #[default]
    Off,
    /// Algorithm 2: the breakaway torque while the joint is stuck, Coulomb once it
    /// moves.
    Breakaway,
    /// The Coulomb torque alone, stuck or moving.
    Coulomb,
}

/// Friction compensation of several joints.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionCompensation {
    mode: Compensation,
    breakaway: Vec<f64>,
    coulomb: Vec<f64>,
    /// `None`: no viscous term.
    viscous: Option<Vec<f64>>,
    stick_velocity: f64,
}

fn non_negative(which: &'static str, v: &[f64]) -> Result<(), GainsError> {
    match v.iter().position(|x| !(x.is_finite() && *x >= 0.0)) {
        None => Ok(()),
        Some(joint) => Err(GainsError::Gain {
            joint,
            which,
            value: v[joint],
        }),
    }
}

impl FrictionCompensation {
    /// Compensation of `mode` with these per-joint torques (N·m) and viscous
    /// coefficients (N·m·s/rad), a joint counting as stuck below `stick_velocity`.
    ///
    /// # Errors
    /// [`GainsError`] for lengths that differ or values that are negative or not
    /// finite.
    pub fn new(
        mode: Compensation,
        breakaway: &[f64],
        coulomb: &[f64],
        viscous: Option<&[f64]>,
        stick_velocity: f64,
    ) -> Result<FrictionCompensation, GainsError> {
        let n = breakaway.len();
        for len in [coulomb.len(), viscous.map_or(n, <[f64]>::len)] {
            if len != n {
                return Err(GainsError::Length {
                    expected: n,
                    found: len,
                });
            }
        }
        non_negative("breakaway", breakaway)?;
        non_negative("coulomb", coulomb)?;
        non_negative("viscous", viscous.unwrap_or(&[]))?;
        if !(stick_velocity.is_finite() && stick_velocity >= 0.0) {
            return Err(GainsError::Limit {
                joint: 0,
                which: "stick velocity",
                value: stick_velocity,
            });
        }
        Ok(FrictionCompensation {
            mode,
            breakaway: breakaway.to_vec(),
            coulomb: coulomb.to_vec(),
            viscous: viscous.map(<[f64]>::to_vec),
            stick_velocity,
        })
    }

    /// The youBot arm's five joints with the published numbers the emulated arm's
    /// plant uses too ([`crate::youbot::friction`]), the viscous term when asked.
    pub fn youbot(mode: Compensation, viscous: bool) -> FrictionCompensation {
        use crate::youbot::friction::{BREAKAWAY, COULOMB_RATIO, STICK_VELOCITY, VISCOUS};
        FrictionCompensation {
            mode,
            breakaway: BREAKAWAY.to_vec(),
            coulomb: BREAKAWAY.iter().map(|b| COULOMB_RATIO * b).collect(),
            viscous: viscous.then(|| vec![VISCOUS; BREAKAWAY.len()]),
            stick_velocity: STICK_VELOCITY,
        }
    }

    /// The compensating torques for the desired and measured velocities, written to
    /// `tau`.
    ///
    /// # Errors
    /// [`GainsError::Length`] when a slice has another length than the joints.
    pub fn torque(
        &self,
        desired_velocity: &[f64],
        velocity: &[f64],
        tau: &mut [f64],
    ) -> Result<(), GainsError> {
        let n = self.breakaway.len();
        for len in [desired_velocity.len(), velocity.len(), tau.len()] {
            if len != n {
                return Err(GainsError::Length {
                    expected: n,
                    found: len,
                });
            }
        }
        for j in 0..n {
            let s = direction(desired_velocity[j]);
            let stuck = velocity[j].abs() <= self.stick_velocity;
            let dry = match self.mode {
                Compensation::Off => 0.0,
                Compensation::Breakaway if stuck => self.breakaway[j],
                Compensation::Breakaway | Compensation::Coulomb => self.coulomb[j],
            };
            let wet = match (&self.viscous, self.mode) {
                (Some(b), m) if m != Compensation::Off => b[j] * desired_velocity[j],
                _ => 0.0,
            };
            tau[j] = s * dry + wet;
        }
        Ok(())
    }
}
