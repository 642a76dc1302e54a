//! [`Plant`]: the arm's rigid-body dynamics on virtual time, driven by the joint
//! modules' motor currents.
//!
//! Per substep of length `h`:
//!
//! 1. the motor currents follow their demands, at once or through the current loop's
//!    first-order lag ([`PlantConfig::current_time_constant`], the exact step
//!    `I += (1 − e^{−h/T})·(I_d − I)`), then the joint torques from them,
//!    `τ_m = I·kt·N` ([`JointDrive::amps_to_torque`],
//!    docs/youbot.md §"Unit conversions": no gearbox efficiency);
//! 2. friction per joint ([`Friction`]): viscous `−b·q̇`; Coulomb `−τ_c·sign(q̇)` while
//!    `|q̇| > v_stick`; below that, stiction cancels the joint's net drive
//!    `τ_m − b·q̇ − (C·q̇ + g)_i` up to the breakaway torque `τ_s`. Cancelling the
//!    *diagonal* drive is exact for one joint and an approximation for the coupled
//!    chain. A joint held by stiction is **stuck** (Karnopp): its velocity is set to
//!    zero and it does not move in that substep, so a slow joint stops instead of
//!    creeping on at up to `v_stick` (with only its net drive cancelled, nothing would
//!    take its remaining velocity away);
//! 3. `q̈` from `(M(q) + diag(J_rotor·N²))·q̈ = τ − C(q, q̇)·q̇ − g(q)` with the
//!    Featherstone-style engine ([`FeatherstoneEngine`]: its CRBA and RNEA, then a
//!    Cholesky solve) on the model in store angles (via
//!    [`youbot::angles`](crate::youbot::angles)). The controllers use the typed
//!    engine, so a matched-model run does not put the same arithmetic on both sides of
//!    the loop. The reflected rotor inertias ([`PlantConfig::rotor_inertia`],
//!    [`rotor_inertia`]) are what the store model lacks;
//! 4. **semi-implicit Euler**: `q̇ += h·q̈`, then `q += h·q̇`. A joint whose velocity
//!    changes sign within a substep while Coulomb friction acts on it is stopped
//!    (`q̇ = 0`): friction cannot reverse motion;
//! 5. **joint stops as an inelastic clamp** (the raw URDF limits, docs/youbot.md §"Joint limits"): past a
//!    limit the angle is set to the limit and an outward velocity to zero. No bounce,
//!    unconditionally stable (a stiff spring-damper would need far smaller substeps);
//! 6. **backlash** ([`PlantConfig::backlash`]) as a dead band between the link and the
//!    motor-side encoder ([`Plant::sensed`], what the joint modules read): the encoder
//!    stays put at a reversal until the link has crossed the gap, then follows it at
//!    the gap's edge (assumption: the motor's own motion inside the gap is not
//!    modelled).
//!
//! [`Plant::step`] splits its `dt` into `n = ⌈dt / max_substep⌉` equal substeps
//! (default `max_substep` 100 µs, the current-loop period of docs/youbot.md §"EtherCAT devices and timing"), so a given
//! sequence of `dt`s always gives the same bits.
//!
//! Defaults ([`PlantConfig::arm`]): friction from jeyaprakash's friction observer
//! (docs/youbot.md §"Friction" \[S4\]: breakaway τ_s = 1.260, 0.956, 0.486, 0.300, 0.177 N·m; Coulomb
//! τ_c = 0.8·τ_s; stick below 0.02 rad/s) and the 0.1 N·m·s/rad viscous placeholder of
//! jeyaprakash's Simbody simulation; candle offsets
//! [`CandleOffsets::quick_reference`]; an ideal current loop, no rotor inertia and no
//! backlash (the gravity-compensation arm; a tracking check sets them,
//! docs/tracking.md §"The emulated arm").
//!
//! ```
//! use std::time::Duration;
//! use semdyn::sim::plant::{Plant, PlantConfig};
//! use semdyn::youbot::{ArmJoint, RawAngles};
//!
//! let model = semdyn::youbot::reference::store_model()?;
//! let mut plant = Plant::new(&model, PlantConfig::arm(), RawAngles::folded())?;
//! // A current on J3 alone (raw J3 lies in −5.18…0): it moves away from its stop.
//! plant.set_current(ArmJoint::J3, -1.0);
//! plant.step(Duration::from_millis(50))?;
//! assert!(plant.state(ArmJoint::J3).position < 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use thiserror::Error;

use crate::conventions::featherstone::FeatherstoneEngine;
use crate::dynamics::{DynamicsEngine, JointSlice};
use crate::model::Model;
use crate::model::statics::StateError;
use crate::youbot::angles::{
    AngleError, CandleOffsets, JointLimits, JointTorques, JointVelocities, Raw, RawAngles, Store,
};
use crate::youbot::joints::{ArmJoint, JOINT_COUNT};
use crate::youbot::units::JointDrive;

use super::joint::{JointPort, MechanicalState};

/// Why the plant refused a model or a step.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum PlantError {
    /// The model does not have the arm's five degrees of freedom.
    #[error("the plant needs a 5-joint arm model, this one has {dof} degrees of freedom")]
    Dof {
        /// The model's degrees of freedom.
        dof: usize,
    },
    /// The dynamics refused the state (it became non-finite).
    #[error("{joint}: the dynamics refused the state: {source}")]
    State {
        /// The first joint with a non-finite value, J1 if none is known.
        joint: ArmJoint,
        /// The engine's error.
        source: StateError,
    },
    /// An angle vector was not finite.
    #[error("plant state: {0}")]
    Angle(#[from] AngleError),
    /// The Featherstone-style engine refused the model.
    #[error("the plant's engine: {0}")]
    Engine(#[source] Box<crate::formats::FormatError>),
    /// A configuration value that is negative or not finite.
    #[error("{joint}: the plant's {what} {value} is not a finite number ≥ 0")]
    Config {
        /// The joint.
        joint: ArmJoint,
        /// `rotor inertia` or `backlash`.
        what: &'static str,
        /// The value.
        value: f64,
    },
}

/// One joint's friction: breakaway (static), Coulomb and viscous terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Breakaway torque τ_s \[N·m\]: what stiction holds below `stick_velocity`.
    pub static_torque: f64,
    /// Coulomb torque τ_c \[N·m\] while moving.
    pub coulomb: f64,
    /// Viscous coefficient b \[N·m·s/rad\].
    pub viscous: f64,
    /// Below this |q̇| \[rad/s\] the joint counts as stuck.
    pub stick_velocity: f64,
}

impl Friction {
    /// No friction at all.
    pub const NONE: Friction = Friction {
        static_torque: 0.0,
        coulomb: 0.0,
        viscous: 0.0,
        stick_velocity: 0.0,
    };

    /// The default for `joint` (see the [module docs](self), docs/youbot.md §"Friction").
    #[must_use]
    pub const fn arm(joint: ArmJoint) -> Friction {
        use crate::youbot::friction::{BREAKAWAY, COULOMB_RATIO, STICK_VELOCITY, VISCOUS};
        let breakaway = BREAKAWAY[joint.index()];
        Friction {
            static_torque: breakaway,
            coulomb: COULOMB_RATIO * breakaway,
            viscous: VISCOUS,
            stick_velocity: STICK_VELOCITY,
        }
    }
}

/// How the plant integrates and what it adds to the rigid bodies.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PlantConfig {
    /// Friction per joint, J1…J5.
    pub friction: [Friction; JOINT_COUNT],
    /// The joint stops in raw angles.
    pub limits: JointLimits<Raw>,
    /// The raw angles of the candle, to convert to the model's store angles.
    pub offsets: CandleOffsets,
    /// The longest integration substep.
    pub max_substep: Duration,
    /// Each joint's rotor inertia reflected through its gearbox, `J_rotor·N²`
    /// \[kg·m², joint side\], added to `M(q)`'s diagonal. Default none (as the store
    /// model); [`rotor_inertia`] gives the data-sheet values.
    pub rotor_inertia: [f64; JOINT_COUNT],
    /// The current loop's time constant: the motor current follows the demand as a
    /// first-order lag. Zero: the current is the demand at once (the default).
    pub current_time_constant: Duration,
    /// Each joint's backlash \[rad, joint side\]: the motor, and the encoder on it,
    /// move through this gap at a reversal before the link follows. Default none.
    pub backlash: [f64; JOINT_COUNT],
}

/// The rotor inertias reflected through the gearboxes \[kg·m², joint side\]: the old
/// KUKA data sheet's motor inertias `Ja` (0.3285, 0.3285, 0.3285, 0.0466, 0.0176,
/// docs/youbot.md §"Old KUKA data sheet (DynDat)"), whose unit the sheet does not give,
/// read as kg·cm² (assumption: the size of a Maxon EC-45/EC-32 flat motor's rotor and
/// its gearbox's first stage), times the gear ratio squared (156, 156, 100, 71, 71,
/// docs/youbot.md §"Joint configuration").
#[must_use]
pub fn rotor_inertia() -> [f64; JOINT_COUNT] {
    const JA_KG_CM2: [f64; JOINT_COUNT] = [0.3285, 0.3285, 0.3285, 0.0466, 0.0176];
    core::array::from_fn(|j| {
        let n = JointDrive::ARM[j].reduction();
        JA_KG_CM2[j] * 1e-4 * n * n
    })
}

impl PlantConfig {
    /// The defaults: jeyaprakash's friction, the URDF stops, the quick-reference offsets,
    /// 100 µs substeps.
    #[must_use]
    pub fn arm() -> Self {
        PlantConfig {
            friction: ArmJoint::ALL.map(Friction::arm),
            limits: JointLimits::urdf(),
            offsets: CandleOffsets::quick_reference(),
            max_substep: Duration::from_micros(100),
            rotor_inertia: [0.0; JOINT_COUNT],
            current_time_constant: Duration::ZERO,
            backlash: [0.0; JOINT_COUNT],
        }
    }

    /// As [`arm`](Self::arm) with no friction.
    #[must_use]
    pub fn frictionless() -> Self {
        PlantConfig {
            friction: [Friction::NONE; JOINT_COUNT],
            ..PlantConfig::arm()
        }
    }
}

/// The arm's mechanics. See the [module docs](self).
#[derive(Debug)]
pub struct Plant {
    engine: FeatherstoneEngine,
    config: PlantConfig,
    q: [f64; JOINT_COUNT],
    qd: [f64; JOINT_COUNT],
    /// The motor-side angle the encoder reads (the link's, across the backlash).
    motor: [f64; JOINT_COUNT],
    /// The current demanded and the one flowing \[A\].
    demand: [f64; JOINT_COUNT],
    amps: [f64; JOINT_COUNT],
    time: Duration,
}

/// A plant shared by the five joint modules.
pub type SharedPlant = Arc<Mutex<Plant>>;

impl Plant {
    /// The plant of `model` (the "true" arm; any 5-joint model in store angles, so
    /// model error can be simulated) at raw angles `initial` (clamped into the
    /// stops), at rest.
    ///
    /// # Errors
    /// [`PlantError::Dof`] unless the model has five degrees of freedom.
    pub fn new(model: &Model, config: PlantConfig, initial: RawAngles) -> Result<Self, PlantError> {
        let dof = model.movable_joints().count();
        if dof != JOINT_COUNT {
            return Err(PlantError::Dof { dof });
        }
        let engine = FeatherstoneEngine::new(model).map_err(|e| PlantError::Engine(Box::new(e)))?;
        for (j, (&r, &b)) in config
            .rotor_inertia
            .iter()
            .zip(&config.backlash)
            .enumerate()
        {
            for (what, value) in [("rotor inertia", r), ("backlash", b)] {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(PlantError::Config {
                        joint: ArmJoint::from_index(j).unwrap_or(ArmJoint::J1),
                        what,
                        value,
                    });
                }
            }
        }
        let (lo, hi) = (config.limits.lower(), config.limits.upper());
        let q = core::array::from_fn(|j| initial.as_array()[j].clamp(lo[j], hi[j]));
        Ok(Plant {
            engine,
            config,
            q,
            qd: [0.0; JOINT_COUNT],
            motor: q,
            demand: [0.0; JOINT_COUNT],
            amps: [0.0; JOINT_COUNT],
            time: Duration::ZERO,
        })
    }

    /// The state of one joint's link (raw convention).
    #[must_use]
    pub fn state(&self, joint: ArmJoint) -> MechanicalState {
        MechanicalState {
            position: self.q[joint.index()],
            velocity: self.qd[joint.index()],
        }
    }

    /// What one joint's motor-side sensors see: the motor's angle (the link's across
    /// the backlash) and the link's velocity.
    #[must_use]
    pub fn sensed(&self, joint: ArmJoint) -> MechanicalState {
        MechanicalState {
            position: self.motor[joint.index()],
            velocity: self.qd[joint.index()],
        }
    }

    /// All raw joint angles.
    #[must_use]
    pub fn positions(&self) -> [f64; JOINT_COUNT] {
        self.q
    }

    /// All raw joint velocities.
    #[must_use]
    pub fn velocities(&self) -> [f64; JOINT_COUNT] {
        self.qd
    }

    /// The plant's virtual time (the sum of the steps).
    #[must_use]
    pub fn time(&self) -> Duration {
        self.time
    }

    /// The motor current demanded of `joint` from now on \[A, joint direction\]; NaN
    /// and infinities count as zero. The current follows it at once, or through the
    /// current loop's lag ([`PlantConfig::current_time_constant`]).
    pub fn set_current(&mut self, joint: ArmJoint, amps: f64) {
        let amps = if amps.is_finite() { amps } else { 0.0 };
        self.demand[joint.index()] = amps;
        if self.config.current_time_constant.is_zero() {
            self.amps[joint.index()] = amps;
        }
    }

    /// The motor current flowing in `joint` \[A, joint direction\].
    #[must_use]
    pub fn current(&self, joint: ArmJoint) -> f64 {
        self.amps[joint.index()]
    }

    /// The gravity torques `g(q)` at the present pose \[N·m, raw direction\]: what the
    /// motors must supply to hold the arm.
    ///
    /// # Errors
    /// [`PlantError`] if the state is not finite.
    pub fn gravity(&self) -> Result<[f64; JOINT_COUNT], PlantError> {
        let q = self.store_angles()?;
        let g = self
            .engine
            .gravity(JointSlice::positions(&q))
            .map_err(state_error)?;
        let g = JointTorques::<Store>::try_new(core::array::from_fn(|j| g[j]))?;
        Ok(g.to_raw().into_array())
    }

    /// Advances by `dt` in equal substeps of at most `max_substep`.
    ///
    /// # Errors
    /// [`PlantError::State`] if the dynamics refuse the state (it went non-finite);
    /// the plant keeps its last good state.
    pub fn step(&mut self, dt: Duration) -> Result<(), PlantError> {
        let max = self
            .config
            .max_substep
            .max(Duration::from_nanos(1))
            .as_nanos();
        let n = dt.as_nanos().div_ceil(max).max(1);
        let h = dt.as_secs_f64() / n as f64;
        for _ in 0..n {
            self.substep(h)?;
        }
        self.time += dt;
        Ok(())
    }

    /// The state in the model's (store) angles.
    fn store_angles(&self) -> Result<[f64; JOINT_COUNT], PlantError> {
        Ok(*RawAngles::try_new(self.q)?
            .to_store(&self.config.offsets)
            .as_array())
    }

    fn substep(&mut self, h: f64) -> Result<(), PlantError> {
        let q = self.store_angles()?;
        let qd = *JointVelocities::<Raw>::try_new(self.qd)?
            .to_store()
            .as_array();
        let lag = self.config.current_time_constant.as_secs_f64();
        if lag > 0.0 {
            // The exact step of a first-order lag over `h`: stable for any substep.
            let k = 1.0 - (-h / lag).exp();
            for (i, d) in self.amps.iter_mut().zip(&self.demand) {
                *i += k * (d - *i);
            }
        }
        let motor: [f64; JOINT_COUNT] =
            core::array::from_fn(|j| JointDrive::ARM[j].amps_to_torque(self.amps[j]));
        // C·q̇ + g, store directions: the bias of the solve and of the stiction balance.
        let bias_store = self
            .engine
            .inverse_dynamics(
                JointSlice::positions(&q),
                JointSlice::velocities(&qd),
                JointSlice::accelerations(&[0.0; JOINT_COUNT]),
            )
            .map_err(state_error)?;
        let bias_store: [f64; JOINT_COUNT] = core::array::from_fn(|j| bias_store[j]);
        let bias = *JointTorques::<Store>::try_new(bias_store)?
            .to_raw()
            .as_array();
        let mut tau = [0.0; JOINT_COUNT];
        let mut coulomb = [false; JOINT_COUNT];
        let mut stuck = [false; JOINT_COUNT];
        for j in 0..JOINT_COUNT {
            let f = &self.config.friction[j];
            let v = self.qd[j];
            let drive = motor[j] - f.viscous * v;
            let friction = if v.abs() > f.stick_velocity {
                coulomb[j] = f.coulomb > 0.0;
                -f.coulomb * v.signum()
            } else {
                let net = drive - bias[j];
                stuck[j] = f.static_torque > 0.0 && net.abs() <= f.static_torque;
                -net.clamp(-f.static_torque, f.static_torque)
            };
            tau[j] = drive + friction;
        }
        let tau_store = *JointTorques::<Raw>::try_new(tau)?.to_store().as_array();
        // (M + diag(J_rotor·N²))·q̈ = τ − C·q̇ − g: the rotor inertias are on the
        // diagonal whatever the joints' directions.
        let mut m = self
            .engine
            .mass_matrix(JointSlice::positions(&q))
            .map_err(state_error)?;
        for (j, r) in self.config.rotor_inertia.iter().enumerate() {
            m[(j, j)] += r;
        }
        let rhs = nalgebra::DVector::from_fn(JOINT_COUNT, |j, _| tau_store[j] - bias_store[j]);
        let qdd = match m.cholesky() {
            Some(c) => c.solve(&rhs),
            None => {
                return Err(PlantError::State {
                    joint: ArmJoint::J1,
                    source: StateError::NotPositiveDefinite { joint: 0 },
                });
            }
        };
        let qdd: [f64; JOINT_COUNT] = core::array::from_fn(|j| qdd[j]);
        let qdd = *crate::youbot::angles::JointAccelerations::<Store>::try_new(qdd)?
            .to_raw()
            .as_array();
        let (lo, hi) = (self.config.limits.lower(), self.config.limits.upper());
        let mut next_q = self.q;
        let mut next_qd = self.qd;
        for j in 0..JOINT_COUNT {
            let mut v = self.qd[j] + h * qdd[j];
            if (coulomb[j] && v * self.qd[j] < 0.0) || stuck[j] {
                v = 0.0;
            }
            let mut p = self.q[j] + h * v;
            if p < lo[j] {
                p = lo[j];
                v = v.max(0.0);
            } else if p > hi[j] {
                p = hi[j];
                v = v.min(0.0);
            }
            next_q[j] = p;
            next_qd[j] = v;
        }
        if next_q.iter().chain(&next_qd).all(|x| x.is_finite()) {
            self.q = next_q;
            self.qd = next_qd;
            // The play operator: the motor side stays put until the link has crossed
            // the gap, then follows it at the gap's edge.
            for j in 0..JOINT_COUNT {
                let half = 0.5 * self.config.backlash[j];
                self.motor[j] = self.motor[j].clamp(self.q[j] - half, self.q[j] + half);
            }
            Ok(())
        } else {
            let joint = (0..JOINT_COUNT)
                .find(|&j| !(next_q[j].is_finite() && next_qd[j].is_finite()))
                .and_then(ArmJoint::from_index)
                .unwrap_or(ArmJoint::J1);
            Err(PlantError::State {
                joint,
                source: StateError::NonFinite {
                    index: joint.index(),
                    value: next_q[joint.index()],
                },
            })
        }
    }
}

/// The engine's error, with the joint it names.
fn state_error(source: StateError) -> PlantError {
    let joint = match &source {
        StateError::NonFinite { index, .. } => ArmJoint::from_index(*index),
        _ => None,
    }
    .unwrap_or(ArmJoint::J1);
    PlantError::State { joint, source }
}

/// One joint's view of a [`SharedPlant`]: the [`JointPort`] of the arm's modules.
/// Its [`step`](JointPort::step) does nothing; the plant's owner steps the plant once
/// for all joints.
#[derive(Debug, Clone)]
pub struct PlantPort {
    plant: SharedPlant,
    joint: ArmJoint,
}

impl PlantPort {
    /// The port of `joint` on `plant`.
    #[must_use]
    pub fn new(plant: SharedPlant, joint: ArmJoint) -> Self {
        PlantPort { plant, joint }
    }

    fn lock(&self) -> MutexGuard<'_, Plant> {
        // A panic elsewhere while holding the lock leaves a usable plant: take it.
        self.plant
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl JointPort for PlantPort {
    fn state(&self) -> MechanicalState {
        self.lock().sensed(self.joint)
    }

    fn set_current(&mut self, amps: f64) {
        self.lock().set_current(self.joint, amps);
    }
}
