//! Trajectory tracking on the arm's five joints: one [`Tracker`] per run, one
//! [`Scheme`] of the seed thesis's (§3.5) or the textbook's, the model's torques from a
//! verified model.
//!
//! Each cycle takes the desired `(q_d, q̇_d, q̈_d)` and the measured `(q, q̇)`, all in the
//! raw (driver) convention, and gives the torque to command and its parts
//! ([`Torques`]). With `τ_PI` the [cascade PI](super::cascade)'s output (the desired
//! velocity fed forward into its velocity set-point, as the thesis's §3.5.3 does) and
//! `ID(q, q̇, q̈) = M(q)·q̈ + C(q, q̇)·q̇ + g(q)` of the controller's model:
//!
//! | scheme | τ | model part |
//! |---|---|---|
//! | [`Cascade`](Scheme::Cascade) (eq. 3.51) | `τ_PI + g(q)` | `g(q)` |
//! | [`Alternate`](Scheme::Alternate) (eq. 3.48) | `τ_PI + C(q, q̇)·q̇ + g(q)` | `C·q̇ + g` |
//! | [`Basic`](Scheme::Basic) (eq. 3.43) | `ID(q, q̇, a_PI)`, the PI's output read as `q̈` | `C·q̇ + g` |
//! | [`ComputedTorque`](Scheme::ComputedTorque) | `ID(q, q̇, q̈_d + K_d·ė + K_p·e)` | `ID(q, q̇, q̈_d)` |
//!
//! In the last two, `M` is the model's plus the configured armature
//! ([`TrackerConfig::armature`]).
//!
//! The friction compensation's torque ([`super::friction`]) is added to each. The
//! "controller part" is what is left: the feedback. In the basic scheme the velocity
//! PI's gains and limit are an acceleration's (rad/s² per rad/s), so the thesis's gains
//! of table 4.1, tuned as torques, give torques as small as the model's inertias (its
//! §4.1 saw 10⁻⁵ N·m).
//!
//! ```
//! use semdyn::control::tracking::{Desired, Gains, Scheme, Tracker, TrackerConfig};
//! use semdyn::verify::{VerifyOptions, verify};
//! use semdyn::youbot::RawAngles;
//! use semdyn::youbot::angles::CandleOffsets;
//!
//! let model = verify(semdyn::youbot::reference::store_model()?, &VerifyOptions::default().states(10), |_| ())?;
//! let config = TrackerConfig::new(Scheme::Alternate, Gains::thesis());
//! let mut tracker = Tracker::new(&model, config)?;
//! // At the candle, at rest, on target: the model's torque alone (gravity).
//! let q = *RawAngles::candle(&CandleOffsets::quick_reference()).as_array();
//! let tau = tracker.cycle(&Desired::at(q), &q, &[0.0; 5])?;
//! assert!(tau.controller.iter().all(|t| t.abs() < 1e-12));
//! assert_eq!(tau.total, tau.model);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use serde::{Deserialize, Serialize};

use super::cascade::{CascadePi, Integration, JointGains, PiGains};
use super::error::GainsError;
use super::friction::{Compensation, FrictionCompensation};
use super::gravcomp::ModelAngles;
use crate::dynamics::{DynamicsEngine, TypedEngine, Workspace};
use crate::model::Model;
use crate::verify::Verified;
use crate::youbot::angles::{CandleOffsets, Store};
use crate::youbot::gravity::{GravityError, raw_gravity, raw_inverse_dynamics};
use crate::youbot::{ArmJoint, JOINT_COUNT, JointAccelerations, JointVelocities, Raw, RawAngles};

/// Which control law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    /// The cascade PI plus gravity (the thesis's eq. 3.51).
    Cascade,
    /// The cascade's output as `q̈` into inverse dynamics (the thesis's "basic").
    Basic,
    /// The cascade's torque plus `C·q̇ + g` (the thesis's "alternate", eq. 3.48).
    Alternate,
    /// The textbook computed-torque PD with the desired acceleration fed forward.
    ComputedTorque,
}

impl Scheme {
    /// Every scheme, in the order of the module's table.
    pub const ALL: [Scheme; 4] = [
        Scheme::Cascade,
        Scheme::Alternate,
        Scheme::Basic,
        Scheme::ComputedTorque,
    ];

    /// The name on the command line (`cascade`, `basic`, `alternate`,
    /// `computed-torque`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Scheme::Cascade => "cascade",
            Scheme::Basic => "basic",
            Scheme::Alternate => "alternate",
            Scheme::ComputedTorque => "computed-torque",
        }
    }

    /// The scheme named `name` (as [`name`](Self::name) writes it).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// The computed-torque PD's gains of one joint: `q̈ = q̈_d + kd·ė + kp·e`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PdGains {
    /// Position gain \[1/s²\].
    pub kp: f64,
    /// Velocity gain \[1/s\].
    pub kd: f64,
}

impl PdGains {
    /// A critically damped pair of natural frequency `omega` \[rad/s\]: `kp = ω²`,
    /// `kd = 2ω`.
    #[must_use]
    pub fn critical(omega: f64) -> PdGains {
        PdGains {
            kp: omega * omega,
            kd: 2.0 * omega,
        }
    }
}

/// One joint's gains, as a gains file writes them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTracking {
    /// The cascade's position PI (rad → rad/s).
    pub position: PiGains,
    /// The cascade's velocity PI (rad/s → N·m, or rad/s² in the basic scheme).
    pub velocity: PiGains,
    /// The velocity set-point's limit \[rad/s\].
    pub velocity_limit: f64,
    /// The velocity PI's output limit \[N·m\].
    pub torque_limit: f64,
    /// The computed-torque PD.
    pub pd: PdGains,
}

/// The gains of all five joints: what `--gains FILE` reads (TOML: `integration` and
/// five `[[joint]]` tables, J1 first).
///
/// ```
/// use semdyn::control::tracking::Gains;
/// let text = Gains::thesis().to_toml();
/// assert_eq!(Gains::from_toml(&text)?, Gains::thesis());
/// # Ok::<(), semdyn::control::tracking::GainsFileError>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gains {
    /// How the PI sums are taken.
    pub integration: IntegrationName,
    /// J1…J5.
    pub joint: Vec<JointTracking>,
}

/// [`Integration`] as a gains file names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegrationName {
    /// [`Integration::PerCycle`].
    PerCycle,
    /// [`Integration::PerSecond`].
    PerSecond,
}

impl From<IntegrationName> for Integration {
    fn from(i: IntegrationName) -> Integration {
        match i {
            IntegrationName::PerCycle => Integration::PerCycle,
            IntegrationName::PerSecond => Integration::PerSecond,
        }
    }
}

/// Why a gains file cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum GainsFileError {
    /// Not TOML of the gains' schema.
    #[error("the gains file: {0}")]
    Toml(#[from] toml::de::Error),
    /// Not five joints.
    #[error("the gains file has {found} [[joint]] tables for the arm's 5 joints")]
    Joints {
        /// Found.
        found: usize,
    },
}

const fn joint(pp: f64, pi: f64, vp: f64, vi: f64, vlim: f64, tlim: f64, pd: f64) -> JointTracking {
    JointTracking {
        position: PiGains { kp: pp, ki: pi },
        velocity: PiGains { kp: vp, ki: vi },
        velocity_limit: vlim,
        torque_limit: tlim,
        pd: PdGains {
            kp: pd * pd,
            kd: 2.0 * pd,
        },
    }
}

impl Gains {
    /// The thesis's table 4.1 for J4 and J5 (summed per cycle), velocity set-points
    /// limited to 1.2 rad/s and torques to the joints' effort limits (2, 1 N·m). The
    /// thesis gives no gains for J1–J3, which its experiment held: here they get
    /// holding gains of the same form, scaled to their inertias (J1 and J2 five times
    /// J4's, J3 twice), and every joint a critically damped computed-torque PD of
    /// 60 rad/s.
    #[must_use]
    pub fn thesis() -> Gains {
        Gains {
            integration: IntegrationName::PerCycle,
            joint: vec![
                joint(1.0, 0.05, 15.0, 0.9, 1.2, 9.5, 60.0),
                joint(1.0, 0.05, 15.0, 0.9, 1.2, 9.5, 60.0),
                joint(1.0, 0.05, 6.0, 0.36, 1.2, 6.0, 60.0),
                joint(0.820, 0.063, 2.900, 0.180, 1.2, 2.0, 60.0),
                joint(1.900, 0.033, 1.500, 0.120, 1.2, 1.0, 60.0),
            ],
        }
    }

    /// Reads a gains file.
    ///
    /// # Errors
    /// [`GainsFileError`] for text that is not the schema or not five joints.
    pub fn from_toml(text: &str) -> Result<Gains, GainsFileError> {
        let gains: Gains = toml::from_str(text)?;
        if gains.joint.len() != JOINT_COUNT {
            return Err(GainsFileError::Joints {
                found: gains.joint.len(),
            });
        }
        Ok(gains)
    }

    /// The gains as a gains file.
    #[must_use]
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// The cascade's gains, J1 first.
    #[must_use]
    pub fn cascade(&self) -> Vec<JointGains> {
        self.joint
            .iter()
            .map(|j| JointGains {
                position: j.position,
                velocity: j.velocity,
                velocity_limit: j.velocity_limit,
                torque_limit: j.torque_limit,
            })
            .collect()
    }
}

/// What a tracker is built with.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackerConfig {
    /// The control law.
    pub scheme: Scheme,
    /// The gains.
    pub gains: Gains,
    /// The friction compensation added.
    pub friction: FrictionCompensation,
    /// The convention of the controller model's angles.
    pub angles: ModelAngles,
    /// The offsets between raw and store angles.
    pub offsets: CandleOffsets,
    /// The control period \[s\].
    pub dt: f64,
    /// Rotor inertias reflected through the gearboxes \[kg·m², joint side\] that the
    /// controller adds to its model's `M(q)` diagonal (Pinocchio's and MuJoCo's
    /// "armature"), in the schemes that use `M`: basic and computed torque. The store
    /// model has none; default zero.
    pub armature: [f64; JOINT_COUNT],
}

impl TrackerConfig {
    /// `scheme` with `gains` at 1 kHz, on a store-angle model with the
    /// quick-reference offsets, without friction compensation.
    #[must_use]
    pub fn new(scheme: Scheme, gains: Gains) -> TrackerConfig {
        TrackerConfig {
            scheme,
            gains,
            friction: FrictionCompensation::youbot(Compensation::Off, false),
            angles: ModelAngles::Store,
            offsets: CandleOffsets::quick_reference(),
            dt: 1e-3,
            armature: [0.0; JOINT_COUNT],
        }
    }
}

/// The desired state of the five joints \[raw: rad, rad/s, rad/s²\].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Desired {
    /// Positions.
    pub q: [f64; JOINT_COUNT],
    /// Velocities.
    pub qd: [f64; JOINT_COUNT],
    /// Accelerations.
    pub qdd: [f64; JOINT_COUNT],
}

impl Desired {
    /// Holding still at `q`.
    #[must_use]
    pub fn at(q: [f64; JOINT_COUNT]) -> Desired {
        Desired {
            q,
            ..Desired::default()
        }
    }
}

/// One cycle's torques \[N·m, raw direction\] and the velocity set-point.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Torques {
    /// What to command: `model + controller + friction`.
    pub total: [f64; JOINT_COUNT],
    /// The model's torque without feedback (see the [module docs](self)).
    pub model: [f64; JOINT_COUNT],
    /// The feedback's torque.
    pub controller: [f64; JOINT_COUNT],
    /// The friction compensation's torque.
    pub friction: [f64; JOINT_COUNT],
    /// The cascade's velocity set-point \[rad/s\] (zero in computed torque).
    pub velocity_setpoint: [f64; JOINT_COUNT],
}

/// Why a tracker cannot be made or a cycle computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TrackingError {
    /// The gains cannot be used.
    #[error("the gains: {0}")]
    Gains(#[from] GainsError),
    /// The model or the state is refused.
    #[error("the model's torques: {0}")]
    Model(#[from] GravityError),
    /// A desired value is not finite.
    #[error("{joint}: the desired {what} is not finite")]
    Desired {
        /// The joint.
        joint: ArmJoint,
        /// `position`, `velocity` or `acceleration`.
        what: &'static str,
    },
}

/// The tracking controller (see the [module docs](self)). Its buffers are made once;
/// a [`cycle`](Self::cycle) does not allocate.
#[derive(Debug)]
pub struct Tracker {
    scheme: Scheme,
    engine: TypedEngine,
    workspace: Workspace,
    cascade: CascadePi,
    pd: [PdGains; JOINT_COUNT],
    friction: FrictionCompensation,
    angles: ModelAngles,
    offsets: CandleOffsets,
    armature: [f64; JOINT_COUNT],
}

impl Tracker {
    /// The tracker of `config` on the verified `model` (the arm's five joints).
    ///
    /// # Errors
    /// [`TrackingError::Gains`] for gains that are not five joints' or not usable;
    /// [`TrackingError::Model`] for a model that is not the arm's five joints.
    pub fn new(model: &Verified<Model>, config: TrackerConfig) -> Result<Tracker, TrackingError> {
        let engine = TypedEngine::new(model);
        if engine.dof() != JOINT_COUNT {
            return Err(GravityError::Dof { dof: engine.dof() }.into());
        }
        if config.gains.joint.len() != JOINT_COUNT {
            return Err(GainsError::Length {
                expected: JOINT_COUNT,
                found: config.gains.joint.len(),
            }
            .into());
        }
        let mut pd = [PdGains { kp: 0.0, kd: 0.0 }; JOINT_COUNT];
        for (j, (slot, g)) in pd.iter_mut().zip(&config.gains.joint).enumerate() {
            for (which, value) in [("pd kp", g.pd.kp), ("pd kd", g.pd.kd)] {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(GainsError::Gain {
                        joint: j,
                        which,
                        value,
                    }
                    .into());
                }
            }
            *slot = g.pd;
        }
        if let Some(j) = config
            .armature
            .iter()
            .position(|a| !(a.is_finite() && *a >= 0.0))
        {
            return Err(GainsError::Gain {
                joint: j,
                which: "armature",
                value: config.armature[j],
            }
            .into());
        }
        let cascade = CascadePi::new(
            &config.gains.cascade(),
            config.gains.integration.into(),
            config.dt,
        )?;
        // The compensation's length is checked once here, so a cycle cannot fail on it.
        config.friction.torque(
            &[0.0; JOINT_COUNT],
            &[0.0; JOINT_COUNT],
            &mut [0.0; JOINT_COUNT],
        )?;
        Ok(Tracker {
            scheme: config.scheme,
            workspace: engine.workspace(),
            engine,
            cascade,
            pd,
            friction: config.friction,
            angles: config.angles,
            offsets: config.offsets,
            armature: config.armature,
        })
    }

    /// The scheme.
    #[must_use]
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Clears the PI sums (before a new run).
    pub fn reset(&mut self) {
        self.cascade.reset();
    }

    /// One cycle: the torques for `desired` at the measured angles `q` and velocities
    /// `qd` (raw).
    ///
    /// # Errors
    /// [`TrackingError`] for a value that is not finite (naming the joint); the sums
    /// are then left as they were before the cycle's PI step.
    pub fn cycle(
        &mut self,
        desired: &Desired,
        q: &[f64; JOINT_COUNT],
        qd: &[f64; JOINT_COUNT],
    ) -> Result<Torques, TrackingError> {
        for (what, v) in [
            ("position", &desired.q),
            ("velocity", &desired.qd),
            ("acceleration", &desired.qdd),
        ] {
            if let Some(j) = v.iter().position(|x| !x.is_finite()) {
                return Err(TrackingError::Desired {
                    joint: ArmJoint::from_index(j).unwrap_or(ArmJoint::J1),
                    what,
                });
            }
        }
        let angles = RawAngles::try_new(*q).map_err(GravityError::from)?;
        let rates = JointVelocities::<Raw>::try_new(*qd).map_err(GravityError::from)?;
        let mut out = Torques::default();
        let mut feedback = [0.0; JOINT_COUNT];
        // The model's part first: a refused state leaves the PI sums untouched.
        out.model = match self.scheme {
            Scheme::Cascade => self.gravity(&angles)?,
            Scheme::Alternate | Scheme::Basic => {
                self.inverse(&angles, &rates, &JointAccelerations::zero())?
            }
            Scheme::ComputedTorque => {
                let a =
                    JointAccelerations::<Raw>::try_new(desired.qdd).map_err(GravityError::from)?;
                let mut tau = self.inverse(&angles, &rates, &a)?;
                for ((t, r), a) in tau.iter_mut().zip(&self.armature).zip(&desired.qdd) {
                    *t += r * a;
                }
                tau
            }
        };
        if self.scheme == Scheme::ComputedTorque {
            for (j, f) in feedback.iter_mut().enumerate() {
                let g = self.pd[j];
                *f = desired.qdd[j] + g.kd * (desired.qd[j] - qd[j]) + g.kp * (desired.q[j] - q[j]);
            }
        } else {
            self.cascade.step_with_feedforward(
                &desired.q,
                &desired.qd,
                q,
                qd,
                &mut out.velocity_setpoint,
                &mut feedback,
            );
        }
        let with_feedback = match self.scheme {
            Scheme::Cascade | Scheme::Alternate => {
                core::array::from_fn(|j| out.model[j] + feedback[j])
            }
            Scheme::Basic | Scheme::ComputedTorque => {
                let a = JointAccelerations::<Raw>::try_new(feedback).map_err(GravityError::from)?;
                let mut tau = self.inverse(&angles, &rates, &a)?;
                for ((t, r), a) in tau.iter_mut().zip(&self.armature).zip(&feedback) {
                    *t += r * a;
                }
                tau
            }
        };
        self.friction
            .torque(&desired.qd, qd, &mut out.friction)
            .map_err(TrackingError::Gains)?;
        for (j, w) in with_feedback.iter().enumerate() {
            out.controller[j] = w - out.model[j];
            out.total[j] = w + out.friction[j];
        }
        Ok(out)
    }

    fn gravity(&mut self, q: &RawAngles) -> Result<[f64; JOINT_COUNT], GravityError> {
        let (e, ws, o) = (&self.engine, &mut self.workspace, &self.offsets);
        Ok(match self.angles {
            ModelAngles::Store => raw_gravity::<Store>(e, ws, o, q),
            ModelAngles::Raw => raw_gravity::<Raw>(e, ws, o, q),
        }?
        .into_array())
    }

    fn inverse(
        &mut self,
        q: &RawAngles,
        qd: &JointVelocities<Raw>,
        qdd: &JointAccelerations<Raw>,
    ) -> Result<[f64; JOINT_COUNT], GravityError> {
        let (e, ws, o) = (&self.engine, &mut self.workspace, &self.offsets);
        Ok(match self.angles {
            ModelAngles::Store => raw_inverse_dynamics::<Store>(e, ws, o, q, qd, qdd),
            ModelAngles::Raw => raw_inverse_dynamics::<Raw>(e, ws, o, q, qd, qdd),
        }?
        .into_array())
    }
}
