//! The cascade PI controller of the seed thesis (its eqs. 3.49–3.51 and table 4.1):
//! per joint, a position PI whose output, limited, is the velocity set-point of a
//! velocity PI whose output, limited, is the controller's torque. The model's torques
//! are added by the scheme that uses it (gravity alone, the thesis's eq. 3.51, or the
//! computed-torque schemes).
//!
//! **The integral** `Σ e·K_i` is summed once per control cycle by default
//! ([`Integration::PerCycle`]), as the thesis's controller does: its gains of table 4.1
//! were tuned against that sum at its loop rate, so they mean nothing per second.
//! [`Integration::PerSecond`] sums `e·Δt` instead, for gains that should not change
//! with the loop rate. **Anti-windup**: a PI whose output is at its limit does not
//! integrate further in the direction that pushes it beyond (conditional
//! integration), so that a long saturation does not leave a sum to unwind.
//!
//! ```
//! use semdyn::control::cascade::{CascadePi, Integration};
//! let mut c = CascadePi::new(&CascadePi::thesis_joints_4_5(&[1.5, 1.5], &[2.0, 1.0]), Integration::PerCycle, 1e-3)?;
//! let (mut v, mut tau) = ([0.0; 2], [0.0; 2]);
//! c.step(&[0.1, 0.0], &[0.0, 0.0], &[0.0, 0.0], &mut v, &mut tau);
//! // Position PI: 0.820·0.1 + 0.063·0.1; velocity PI on that set-point.
//! assert!((v[0] - (0.082 + 0.0063)).abs() < 1e-12);
//! assert!((tau[0] - (2.9 + 0.18) * v[0]).abs() < 1e-12);
//! # Ok::<(), semdyn::control::GainsError>(())
//! ```

use super::error::GainsError;

/// A PI's gains.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PiGains {
    /// Proportional.
    pub kp: f64,
    /// Integral (per cycle or per second: [`Integration`]).
    pub ki: f64,
}

/// One joint's cascade: the two PIs and their output limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointGains {
    /// The position PI (rad → rad/s).
    pub position: PiGains,
    /// The velocity PI (rad/s → N·m).
    pub velocity: PiGains,
    /// The velocity set-point's limit (rad/s).
    pub velocity_limit: f64,
    /// The torque's limit (N·m).
    pub torque_limit: f64,
}

/// How the integral is summed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integration {
    /// `Σ e` over cycles (the thesis's).
    #[default]
    PerCycle,
    /// `Σ e·Δt` (gains per second).
    PerSecond,
}

/// One PI with its sum and limit.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pi {
    gains: PiGains,
    limit: f64,
    sum: f64,
}

impl Pi {
    /// The output `offset + kp·e + ki·Σ` for error `e`, limited, the sum advanced by
    /// `de` (`e` or `e·Δt`) unless the output is held at its limit in that direction.
    fn step(&mut self, offset: f64, e: f64, de: f64) -> f64 {
        let unclamped = offset + self.gains.kp * e + self.gains.ki * (self.sum + de);
        let out = unclamped.clamp(-self.limit, self.limit);
        if out == unclamped || (unclamped > self.limit) != (de > 0.0) {
            self.sum += de;
        }
        (offset + self.gains.kp * e + self.gains.ki * self.sum).clamp(-self.limit, self.limit)
    }
}

/// The cascade PI of several joints. Its state is the two sums per joint, allocated
/// once; [`step`](Self::step) does not allocate.
#[derive(Clone, Debug, PartialEq)]
pub struct CascadePi {
    position: Vec<Pi>,
    velocity: Vec<Pi>,
    integration: Integration,
    dt: f64,
}

fn gain(joint: usize, which: &'static str, value: f64) -> Result<(), GainsError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(GainsError::Gain {
            joint,
            which,
            value,
        })
    }
}

fn limit(joint: usize, which: &'static str, value: f64) -> Result<(), GainsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(GainsError::Limit {
            joint,
            which,
            value,
        })
    }
}

impl CascadePi {
    /// A cascade of `gains` (one per controlled joint), summing as `integration`,
    /// at a cycle of `dt` seconds.
    ///
    /// # Errors
    /// [`GainsError`] for a gain that is negative or not finite, a limit or `dt` that
    /// is not positive.
    pub fn new(
        gains: &[JointGains],
        integration: Integration,
        dt: f64,
    ) -> Result<CascadePi, GainsError> {
        limit(0, "period", dt)?;
        for (j, g) in gains.iter().enumerate() {
            gain(j, "position kp", g.position.kp)?;
            gain(j, "position ki", g.position.ki)?;
            gain(j, "velocity kp", g.velocity.kp)?;
            gain(j, "velocity ki", g.velocity.ki)?;
            limit(j, "velocity limit", g.velocity_limit)?;
            limit(j, "torque limit", g.torque_limit)?;
        }
        let pi = |gains: PiGains, limit: f64| Pi {
            gains,
            limit,
            sum: 0.0,
        };
        Ok(CascadePi {
            position: gains
                .iter()
                .map(|g| pi(g.position, g.velocity_limit))
                .collect(),
            velocity: gains
                .iter()
                .map(|g| pi(g.velocity, g.torque_limit))
                .collect(),
            integration,
            dt,
        })
    }

    /// The thesis's gains for joints 4 and 5 (its table 4.1: position P 0.820 /
    /// 1.900, I 0.063 / 0.033; velocity P 2.900 / 1.500, I 0.180 / 0.120, integrated
    /// per cycle), with the given velocity and torque limits.
    pub fn thesis_joints_4_5(
        velocity_limit: &[f64; 2],
        torque_limit: &[f64; 2],
    ) -> [JointGains; 2] {
        let joint = |pp, pi, vp, vi, k: usize| JointGains {
            position: PiGains { kp: pp, ki: pi },
            velocity: PiGains { kp: vp, ki: vi },
            velocity_limit: velocity_limit[k],
            torque_limit: torque_limit[k],
        };
        [
            joint(0.820, 0.063, 2.900, 0.180, 0),
            joint(1.900, 0.033, 1.500, 0.120, 1),
        ]
    }

    /// The controlled joints.
    pub fn joints(&self) -> usize {
        self.position.len()
    }

    /// Clears both sums (before a new run).
    pub fn reset(&mut self) {
        for p in self.position.iter_mut().chain(&mut self.velocity) {
            p.sum = 0.0;
        }
    }

    /// One cycle: from the desired and measured positions and the measured
    /// velocities, the velocity set-points (written to `velocity_setpoint`) and the
    /// controller's torques (to `tau`), all of [`joints`](Self::joints) entries.
    ///
    /// # Panics
    /// When a slice has another length (a programming error of the caller).
    pub fn step(
        &mut self,
        q_desired: &[f64],
        q: &[f64],
        qd: &[f64],
        velocity_setpoint: &mut [f64],
        tau: &mut [f64],
    ) {
        self.cycle(q_desired, |_| 0.0, q, qd, velocity_setpoint, tau);
    }

    /// [`step`](Self::step) with the desired velocity `qd_desired` added to the
    /// position PI's output before the limit (the thesis's §3.5.3: the trajectory's
    /// derivative fed forward, so that the joint does not start late).
    ///
    /// # Panics
    /// When a slice has another length.
    pub fn step_with_feedforward(
        &mut self,
        q_desired: &[f64],
        qd_desired: &[f64],
        q: &[f64],
        qd: &[f64],
        velocity_setpoint: &mut [f64],
        tau: &mut [f64],
    ) {
        assert_eq!(qd_desired.len(), self.joints(), "the desired velocities");
        self.cycle(q_desired, |j| qd_desired[j], q, qd, velocity_setpoint, tau);
    }

    fn cycle(
        &mut self,
        q_desired: &[f64],
        feedforward: impl Fn(usize) -> f64,
        q: &[f64],
        qd: &[f64],
        velocity_setpoint: &mut [f64],
        tau: &mut [f64],
    ) {
        let n = self.joints();
        assert!(
            q_desired.len() == n
                && q.len() == n
                && qd.len() == n
                && velocity_setpoint.len() == n
                && tau.len() == n,
            "the cascade controls {n} joints"
        );
        let scale = match self.integration {
            Integration::PerCycle => 1.0,
            Integration::PerSecond => self.dt,
        };
        for j in 0..n {
            let e = q_desired[j] - q[j];
            let v = self.position[j].step(feedforward(j), e, e * scale);
            let ev = v - qd[j];
            velocity_setpoint[j] = v;
            tau[j] = self.velocity[j].step(0.0, ev, ev * scale);
        }
    }
}
