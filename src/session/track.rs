//! A tracking check: the arm brought up, moved slowly from where it is to the
//! trajectory's start, the trajectory tracked on the chosen joints (the others held),
//! the arm brought back to where it started; every cycle through the safety layer,
//! every cycle recorded; then the verdict against a tolerance.
//!
//! The phases, on the cycle's 1 ms clock:
//!
//! 1. **approach**: a minimum-jerk move (`10s³ − 15s⁴ + 6s⁵`) from the first angles read
//!    to the trajectory's start, its peak rate at most [`Plan::approach_velocity`],
//!    then [`SETTLE`] holding the start;
//! 2. **track**: [`Plan::duration`] seconds of the trajectory, sampled from
//!    [`Plan::start_time`] on (a sine from its lowest point, where it is at rest);
//! 3. **return**: the same kind of move back to the first angles read, then [`SETTLE`].
//!
//! The errors `q_d − q` (the angles as the encoders read them) are taken over the
//! track phase alone, on the tracked joints. The verdict passes when every tracked
//! joint stayed within the tolerance and nothing tripped.
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use semdyn::control::tracking::{Gains, Scheme, TrackerConfig};
//! use semdyn::session::arm::{Arm, EmulatedArm, PlantOptions};
//! use semdyn::session::track::{Plan, TrajectoryKind, run};
//! use semdyn::verify::{VerifyOptions, verify};
//! use semdyn::youbot::{ArmJoint, RawAngles};
//! use semdyn::youbot::angles::CandleOffsets;
//!
//! let model = verify(semdyn::youbot::reference::store_model()?, &VerifyOptions::default().states(10), |_| ())?;
//! let candle = RawAngles::candle(&CandleOffsets::quick_reference());
//! // The arm a tracking check faces: the rotors' inertia, encoder noise, a current loop.
//! let mut arm = EmulatedArm::at(candle);
//! arm.realism = PlantOptions::realistic();
//! let mut plan = Plan::new(model, TrackerConfig::new(Scheme::Alternate, Gains::thesis()), Arm::Emulated(arm));
//! plan.joints = vec![ArmJoint::J5];
//! plan.trajectory = TrajectoryKind::Sine { period: 2.0, margin: 0.5, velocity: 0.5 };
//! plan.duration = 1.0;
//! plan.tolerance = 0.05;
//! let outcome = run(&plan, &AtomicBool::new(false), |_| ())?;
//! assert!(outcome.passed(), "{:?}", outcome.faults);
//! assert!(outcome.joints[0].max_abs_error < 0.05);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt::Write as _;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

#[cfg(target_os = "linux")]
use super::arm::bring_up_ethercat;
use super::arm::{Arm, Event, SessionError, bring_up_emulated};
use crate::bus::{ArmBus, ArmState};
use crate::control::Trip;
use crate::control::excitation::{self, ExcitationError, Limits, Optimised, Settings};
use crate::control::gravcomp::{four_places, percentiles, timing_table};
use crate::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use crate::control::tracking::{Desired, Gains, Torques, Tracker, TrackerConfig, TrackingError};
use crate::control::trajectory::{Fourier, Sine, Step, Trajectory};
use crate::control::velocity::{Estimator, VelocityEstimator};
use crate::model::Model;
use crate::report::plot::{Chart, Line};
use crate::verify::Verified;
use crate::youbot::angles::{AngleError, JointLimits, Store};
use crate::youbot::{ArmJoint, JOINT_COUNT, JointTorques, JointVelocities, Raw, RawAngles};

/// How long the arm holds still after each move \[s\].
pub const SETTLE: f64 = 1.0;

/// The control period \[s\].
const DT: f64 = 1e-3;

/// Which trajectory the tracked joints follow.
#[derive(Clone, Debug, PartialEq)]
pub enum TrajectoryKind {
    /// The thesis's sine (its eqs. 3.52–3.55) about the first angles read: the
    /// amplitude from the joint's limits less `margin` and from `velocity` (the peak
    /// rate).
    Sine {
        /// T_f \[s\].
        period: f64,
        /// Margin inside the joint limits \[rad\].
        margin: f64,
        /// The peak rate allowed \[rad/s\].
        velocity: f64,
    },
    /// A step of `size` rad on every tracked joint `at` seconds into the phase (the
    /// tuning experiment).
    Step {
        /// The step \[rad\].
        size: f64,
        /// When \[s\].
        at: f64,
    },
    /// A finite Fourier series; its joints are the tracked joints in order, its
    /// offsets `q0` in raw angles.
    Fourier(Fourier),
}

/// What to run.
#[derive(Debug)]
pub struct Plan {
    /// The controller's model, verified.
    pub controller: Verified<Model>,
    /// The controller.
    pub tracker: TrackerConfig,
    /// How velocities are estimated from the encoder angles.
    pub estimator: Estimator,
    /// The tracked joints (the others hold where they start).
    pub joints: Vec<ArmJoint>,
    /// What they track.
    pub trajectory: TrajectoryKind,
    /// When in the trajectory tracking starts \[s\]; `None`: at rest if the trajectory
    /// has such a time (a sine's lowest point), else 0.
    pub start_time: Option<f64>,
    /// How long the track phase lasts \[s\].
    pub duration: f64,
    /// The largest |error| a tracked joint may show \[rad\].
    pub tolerance: f64,
    /// The largest rate of the approach and the return \[rad/s\].
    pub approach_velocity: f64,
    /// The safety layer's torque limits.
    pub limits: TorqueLimitSet,
    /// On EtherCAT, the longest a cycle's exchange may take before it is an overrun
    /// (1 ms for the real arm at 1 kHz; an emulator sharing a loaded machine needs
    /// more).
    pub cycle_budget: Duration,
    /// The arm.
    pub arm: Arm,
}

impl Plan {
    /// Joints 4 and 5 on the thesis's sine (10 s, 0.5 rad margin, 1.2 rad/s) for two
    /// periods, velocities by a 50 Hz low-pass of the encoder differences (the
    /// thesis's moving average of 10 makes J5's velocity loop ring,
    /// docs/tracking.md §"The controllers"), a tolerance of 0.05 rad, approaching at
    /// 0.3 rad/s.
    #[must_use]
    pub fn new(controller: Verified<Model>, tracker: TrackerConfig, arm: Arm) -> Plan {
        Plan {
            controller,
            tracker,
            estimator: Estimator::LowPass { hz: 50.0 },
            joints: vec![ArmJoint::J4, ArmJoint::J5],
            trajectory: TrajectoryKind::Sine {
                period: 10.0,
                margin: 0.5,
                velocity: 1.2,
            },
            start_time: None,
            duration: 20.0,
            tolerance: 0.05,
            approach_velocity: 0.3,
            limits: TorqueLimitSet::Existing,
            cycle_budget: Duration::from_millis(1),
            arm,
        }
    }
}

/// The youBot's optimised excitation ([`excitation::optimise`]) of `joints` about
/// the raw angles `hold` (the candle, as the arm starts there), in raw angles: each
/// joint's excursion its room inside the joint limits less 0.5 rad, at most 1 rad;
/// the series in raw angles, `cond(K)` as the model's (the signs change no singular
/// value);
/// at most 0.8 rad/s and 2 rad/s²; T_f = 10 s, four harmonics.
///
/// # Errors
/// [`ExcitationError`] when the optimisation cannot be made.
pub fn excitation(
    joints: &[ArmJoint],
    hold: &[f64; JOINT_COUNT],
) -> Result<Optimised, ExcitationError> {
    let model = crate::youbot::reference::store_model()
        .map_err(|_| ExcitationError::Settings("the store model does not load"))?;
    let view = crate::model::DynamicsView::new(&model);
    let offsets = crate::youbot::angles::CandleOffsets::quick_reference();
    let raw = RawAngles::try_new(*hold).map_err(|_| ExcitationError::Limits)?;
    let hold_store = raw.to_store(&offsets);
    let signs = *JointVelocities::<Store>::try_new([1.0; JOINT_COUNT])
        .map_err(|_| ExcitationError::Limits)?
        .to_raw()
        .as_array();
    let range: JointLimits<Raw> = JointLimits::urdf();
    let index: Vec<usize> = joints.iter().map(|j| j.index()).collect();
    let room =
        |j: usize| ((hold[j] - range.lower()[j]).min(range.upper()[j] - hold[j]) - 0.5).min(1.0);
    let limits = Limits {
        excursion: index.iter().map(|&j| room(j)).collect(),
        velocity: vec![0.8; index.len()],
        acceleration: vec![2.0; index.len()],
    };
    let best = excitation::optimise(
        &view,
        hold_store.as_array(),
        &index,
        &limits,
        &Settings::default(),
    )?;
    let (omega, _, a, b) = best.trajectory.parts();
    let sign = |k: usize, c: &[f64]| c.iter().map(|x| signs[index[k]] * x).collect::<Vec<_>>();
    let a: Vec<Vec<f64>> = a.iter().enumerate().map(|(k, c)| sign(k, c)).collect();
    let b: Vec<Vec<f64>> = b.iter().enumerate().map(|(k, c)| sign(k, c)).collect();
    let q0: Vec<f64> = index.iter().map(|&j| hold[j]).collect();
    Ok(Optimised {
        trajectory: Fourier::new(omega, &q0, &a, &b)?,
        ..best
    })
}

/// One cycle as recorded (raw convention, SI).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Sample {
    /// Time since the first cycle \[s\].
    pub t: f64,
    /// The phase.
    pub phase: Phase,
    /// The desired state.
    pub desired: Desired,
    /// The angles read.
    pub q: [f64; JOINT_COUNT],
    /// The velocities estimated.
    pub qd: [f64; JOINT_COUNT],
    /// The torques computed (the safety layer clamps them to its limits).
    pub torques: Torques,
    /// The motor currents the joints report \[A\].
    pub current: [f64; JOINT_COUNT],
}

/// A run's phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Phase {
    /// To the trajectory's start, and holding it.
    #[default]
    Approach,
    /// The trajectory.
    Track,
    /// Back to the first angles read, and holding them.
    Return,
}

impl Phase {
    /// `approach`, `track`, `return`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Phase::Approach => "approach",
            Phase::Track => "track",
            Phase::Return => "return",
        }
    }
}

/// One tracked joint's errors over the track phase.
#[derive(Clone, Debug, PartialEq)]
pub struct JointResult {
    /// The joint.
    pub joint: ArmJoint,
    /// max |q_d − q| \[rad\].
    pub max_abs_error: f64,
    /// The root mean square of `q_d − q` \[rad\].
    pub rms_error: f64,
    /// RMS of the model's torque, the controller's and the friction compensation's
    /// \[N·m\] (the thesis's fig. 4.7 split).
    pub rms_torque: [f64; 3],
    /// max |commanded torque| \[N·m\].
    pub max_torque: f64,
}

/// What stopped a run before its end.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Fault {
    /// The safety layer tripped (it then holds the arm at zero velocity).
    #[error(transparent)]
    Tripped(#[from] Trip),
    /// The controller could not compute a torque (the layer was then tripped).
    #[error("the controller: {0}")]
    Tracking(#[from] TrackingError),
    /// The torque computed is not finite (the layer was then tripped).
    #[error("the command: {0}")]
    Command(#[from] AngleError),
}

/// What a run did.
#[derive(Debug)]
pub struct Outcome {
    /// The tracked joints' results, in the plan's order.
    pub joints: Vec<JointResult>,
    /// What stopped the run early, if anything.
    pub faults: Vec<Fault>,
    /// Whether the operator stopped it.
    pub interrupted: bool,
    /// Cycles run.
    pub cycles: usize,
    /// Cycles of the track phase run.
    pub track_cycles: usize,
    /// The track phase's planned cycles.
    pub planned_track_cycles: usize,
    /// The controller's compute per cycle (estimator, trajectory, tracker): p50, p99,
    /// max.
    pub compute: [Duration; 3],
    /// The whole cycle with the bus exchange: p50, p99, max.
    pub cycle: [Duration; 3],
    /// The tolerance the verdict used \[rad\].
    pub tolerance: f64,
    /// Every cycle.
    pub samples: Vec<Sample>,
}

impl Outcome {
    /// Every tracked joint within the tolerance over the whole track phase, nothing
    /// tripped, nobody interrupted.
    #[must_use]
    pub fn passed(&self) -> bool {
        self.faults.is_empty()
            && !self.interrupted
            && self.track_cycles == self.planned_track_cycles
            && self
                .joints
                .iter()
                .all(|j| j.max_abs_error <= self.tolerance)
    }
}

/// The desired motion of all five joints over the whole run.
struct Motion {
    trajectory: Box<dyn Trajectory + Send>,
    tracked: Vec<usize>,
    start: [f64; JOINT_COUNT],
    /// Where the trajectory begins (all five joints: the others at `start`).
    first: [f64; JOINT_COUNT],
    /// Where it ends.
    last: [f64; JOINT_COUNT],
    t0: f64,
    approach: f64,
    track: f64,
    back: f64,
    /// Buffers for one sample of the trajectory.
    buf: [Vec<f64>; 3],
}

/// A minimum-jerk move from `a` to `b` over `t_total`, at `t`: (q, q̇, q̈).
fn min_jerk(a: f64, b: f64, t: f64, t_total: f64) -> (f64, f64, f64) {
    if t_total <= 0.0 || t >= t_total {
        return (b, 0.0, 0.0);
    }
    let s = (t / t_total).max(0.0);
    let d = b - a;
    let p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    let v = 30.0 * s * s * (1.0 - s) * (1.0 - s) / t_total;
    let acc = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (t_total * t_total);
    (a + d * p, d * v, d * acc)
}

/// The duration of a minimum-jerk move between `a` and `b` whose peak rate (1.875·Δ/T)
/// is at most `v`, at least 0.5 s.
fn move_time(a: &[f64; JOINT_COUNT], b: &[f64; JOINT_COUNT], v: f64) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    (1.875 * d / v).max(0.5)
}

impl Motion {
    fn new(plan: &Plan, start: [f64; JOINT_COUNT]) -> Result<Motion, SessionError> {
        let tracked: Vec<usize> = plan.joints.iter().map(|j| j.index()).collect();
        let n = tracked.len();
        let limits: JointLimits<Raw> = JointLimits::urdf();
        let (trajectory, t0): (Box<dyn Trajectory + Send>, f64) = match &plan.trajectory {
            TrajectoryKind::Sine {
                period,
                margin,
                velocity,
            } => {
                let l: Vec<(f64, f64, f64)> = tracked
                    .iter()
                    .map(|&j| (limits.lower()[j], limits.upper()[j], *velocity))
                    .collect();
                let c: Vec<f64> = tracked.iter().map(|&j| start[j]).collect();
                let s = Sine::within(&l, &c, *period, *margin)?;
                let rest = 0.75 * s.period();
                (Box::new(s), plan.start_time.unwrap_or(rest))
            }
            TrajectoryKind::Step { size, at } => {
                let from: Vec<f64> = tracked.iter().map(|&j| start[j]).collect();
                let to: Vec<f64> = from.iter().map(|q| q + size).collect();
                (
                    Box::new(Step::new(&from, &to, *at)?),
                    plan.start_time.unwrap_or(0.0),
                )
            }
            TrajectoryKind::Fourier(f) => {
                if f.joints() != n {
                    return Err(SessionError::Trajectory(
                        crate::control::trajectory::TrajectoryError::Length {
                            what: "the Fourier series",
                            expected: n,
                            found: f.joints(),
                        },
                    ));
                }
                (Box::new(f.clone()), plan.start_time.unwrap_or(0.0))
            }
        };
        let mut m = Motion {
            trajectory,
            tracked,
            start,
            first: start,
            last: start,
            t0,
            approach: 0.0,
            track: plan.duration,
            back: 0.0,
            buf: [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        };
        m.first = m.on_trajectory(t0).q;
        m.last = m.on_trajectory(t0 + plan.duration).q;
        m.approach = move_time(&start, &m.first, plan.approach_velocity) + SETTLE;
        m.back = move_time(&m.last, &start, plan.approach_velocity) + SETTLE;
        Ok(m)
    }

    /// The trajectory at its own time `t`, the untracked joints at the start.
    fn on_trajectory(&mut self, t: f64) -> Desired {
        let [q, qd, qdd] = &mut self.buf;
        self.trajectory.sample(t, q, qd, qdd);
        let mut d = Desired::at(self.start);
        for (k, &j) in self.tracked.iter().enumerate() {
            d.q[j] = q[k];
            d.qd[j] = qd[k];
            d.qdd[j] = qdd[k];
        }
        d
    }

    fn total(&self) -> f64 {
        self.approach + self.track + self.back
    }

    /// The desired state and the phase at run time `t`.
    fn at(&mut self, t: f64) -> (Desired, Phase) {
        let between = |a: &[f64; JOINT_COUNT], b: &[f64; JOINT_COUNT], t: f64, moving: f64| {
            let mut d = Desired::default();
            for j in 0..JOINT_COUNT {
                (d.q[j], d.qd[j], d.qdd[j]) = min_jerk(a[j], b[j], t, moving);
            }
            d
        };
        if t < self.approach {
            let (a, b) = (self.start, self.first);
            (between(&a, &b, t, self.approach - SETTLE), Phase::Approach)
        } else if t < self.approach + self.track {
            let s = self.t0 + t - self.approach;
            (self.on_trajectory(s), Phase::Track)
        } else {
            let (a, b) = (self.last, self.start);
            let s = t - self.approach - self.track;
            (between(&a, &b, s, self.back - SETTLE), Phase::Return)
        }
    }
}

/// Runs `plan` (see the [module docs](self)); `stop` ends it early (the arm is then
/// held by the safety layer's trip of the next cycle: zero velocity), `events` hears
/// the bring-up.
///
/// # Errors
/// [`SessionError`] when the run cannot start: the controller or its gains, the
/// estimator, the trajectory, the limits, the arm. Faults during the run are in the
/// [`Outcome`].
pub fn run(
    plan: &Plan,
    stop: &AtomicBool,
    mut events: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    let tracker = Tracker::new(&plan.controller, plan.tracker.clone())?;
    let estimator = VelocityEstimator::new(plan.estimator, JOINT_COUNT, DT)?;
    let limits = SafetyLimits::youbot(plan.limits);
    limits.validate()?;
    // The trajectory is checked before the arm comes up (the start angles are not
    // known yet: the candle stands in).
    let _ = Motion::new(plan, *RawAngles::candle(&plan.tracker.offsets).as_array())?;
    match &plan.arm {
        Arm::Emulated(e) => {
            let (arm, _emulator) = bring_up_emulated(e, &mut events)?;
            track(plan, arm, limits, tracker, estimator, stop, true)
        }
        Arm::Ethercat { iface, identity } => {
            let options = crate::bus::ethercat::BringUpOptions {
                cycle_budget: plan.cycle_budget,
                identity: *identity,
                ..crate::bus::ethercat::BringUpOptions::default()
            };
            ethercat(
                plan, iface, options, limits, tracker, estimator, stop, events,
            )
        }
    }
}

#[cfg(target_os = "linux")]
#[allow(clippy::too_many_arguments)]
fn ethercat(
    plan: &Plan,
    iface: &str,
    options: crate::bus::ethercat::BringUpOptions,
    limits: SafetyLimits,
    tracker: Tracker,
    estimator: VelocityEstimator,
    stop: &AtomicBool,
    mut events: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    let arm = bring_up_ethercat(iface, options, &mut events)?;
    track(plan, arm, limits, tracker, estimator, stop, false)
}

#[cfg(not(target_os = "linux"))]
#[allow(clippy::too_many_arguments)]
fn ethercat(
    _: &Plan,
    _: &str,
    _: crate::bus::ethercat::BringUpOptions,
    _: SafetyLimits,
    _: Tracker,
    _: VelocityEstimator,
    _: &AtomicBool,
    _: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    Err(SessionError::NoRawSocket)
}

/// The loop (see the [module docs](self)), then the bus closed.
fn track<B: ArmBus>(
    plan: &Plan,
    arm: B,
    limits: SafetyLimits,
    mut tracker: Tracker,
    mut estimator: VelocityEstimator,
    stop: &AtomicBool,
    free_running: bool,
) -> Result<Outcome, SessionError> {
    let mut layer = SafetyLayer::new(arm, limits)?;
    let mut outcome = Outcome {
        joints: Vec::new(),
        faults: Vec::new(),
        interrupted: false,
        cycles: 0,
        track_cycles: 0,
        planned_track_cycles: (plan.duration / DT).round() as usize,
        compute: [Duration::ZERO; 3],
        cycle: [Duration::ZERO; 3],
        tolerance: plan.tolerance,
        samples: Vec::new(),
    };
    // The first read, with no torque for one cycle.
    let mut state = match layer.torque_cycle(&JointTorques::zero()) {
        Ok(s) => s,
        Err(trip) => {
            outcome.faults.push(trip.into());
            let _ = layer.into_bus().close();
            return Ok(outcome);
        }
    };
    let start = state.joints.map(|j| j.position);
    let mut motion = Motion::new(plan, start)?;
    let total = (motion.total() / DT).round() as usize;
    outcome.samples.reserve_exact(total);
    let mut compute = Vec::with_capacity(total);
    let mut cycle = Vec::with_capacity(total);
    let mut qd = [0.0; JOINT_COUNT];
    let clock = Instant::now();
    for k in 0..total {
        if stop.load(Ordering::Relaxed) {
            outcome.interrupted = true;
            let _ = layer.halt();
            break;
        }
        if !free_running {
            let due = clock + Duration::from_millis(k as u64);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
        let t0 = Instant::now();
        let t = k as f64 * DT;
        let q = state.joints.map(|j| j.position);
        let (desired, phase) = motion.at(t);
        estimator.update(&q, &mut qd);
        let torques = match tracker.cycle(&desired, &q, &qd) {
            Ok(t) => t,
            Err(e) => {
                let _ = layer.halt();
                outcome.faults.push(Fault::Tracking(e));
                break;
            }
        };
        compute.push(t0.elapsed());
        outcome.samples.push(Sample {
            t,
            phase,
            desired,
            q,
            qd,
            torques,
            current: current(&state),
        });
        let command = match JointTorques::<Raw>::try_new(torques.total) {
            Ok(c) => c,
            Err(e) => {
                let _ = layer.halt();
                outcome.faults.push(Fault::Command(e));
                break;
            }
        };
        let result = layer.torque_cycle(&command);
        cycle.push(t0.elapsed());
        outcome.cycles += 1;
        if phase == Phase::Track {
            outcome.track_cycles += 1;
        }
        match result {
            Ok(s) => state = s,
            Err(trip) => {
                outcome.faults.push(trip.into());
                break;
            }
        }
    }
    let _ = layer.into_bus().close();
    outcome.compute = percentiles(&mut compute);
    outcome.cycle = percentiles(&mut cycle);
    outcome.joints = plan
        .joints
        .iter()
        .map(|&j| joint_result(j, &outcome.samples))
        .collect();
    Ok(outcome)
}

fn current(state: &ArmState) -> [f64; JOINT_COUNT] {
    state.joints.map(|j| j.current)
}

/// A joint's errors and torques over the track phase's samples: each sample's desired
/// angle against the angle read in the same cycle (what the controller acted on).
fn joint_result(joint: ArmJoint, samples: &[Sample]) -> JointResult {
    let j = joint.index();
    let (mut max, mut sq, mut n) = (0.0f64, 0.0, 0usize);
    let mut torque_sq = [0.0; 3];
    let mut max_torque = 0.0f64;
    for s in samples.iter().filter(|s| s.phase == Phase::Track) {
        let e = s.desired.q[j] - s.q[j];
        max = max.max(e.abs());
        sq += e * e;
        n += 1;
        for (acc, v) in torque_sq.iter_mut().zip([
            s.torques.model[j],
            s.torques.controller[j],
            s.torques.friction[j],
        ]) {
            *acc += v * v;
        }
        max_torque = max_torque.max(s.torques.total[j].abs());
    }
    let rms = |x: f64| if n == 0 { 0.0 } else { (x / n as f64).sqrt() };
    JointResult {
        joint,
        max_abs_error: max,
        rms_error: rms(sq),
        rms_torque: torque_sq.map(rms),
        max_torque,
    }
}

impl Outcome {
    /// `{"joints": [{"name", "max_abs_error", "rms_error"}], "faults": [...],
    /// "cycles": N, "verdict": "pass" | "fail", ...}`.
    #[must_use]
    pub fn json(&self) -> serde_json::Value {
        let us = |d: Duration| d.as_secs_f64() * 1e6;
        serde_json::json!({
            "joints": self.joints.iter().map(|j| serde_json::json!({
                "name": j.joint.to_string(),
                "max_abs_error": j.max_abs_error,
                "rms_error": j.rms_error,
                "rms_model_torque": j.rms_torque[0],
                "rms_controller_torque": j.rms_torque[1],
                "rms_friction_torque": j.rms_torque[2],
                "max_torque": j.max_torque,
            })).collect::<Vec<_>>(),
            "faults": self.faults.iter().map(ToString::to_string).collect::<Vec<_>>(),
            "interrupted": self.interrupted,
            "cycles": self.cycles,
            "track_cycles": self.track_cycles,
            "tolerance": self.tolerance,
            "compute_us": {"p50": us(self.compute[0]), "p99": us(self.compute[1]), "max": us(self.compute[2])},
            "cycle_us": {"p50": us(self.cycle[0]), "p99": us(self.cycle[1]), "max": us(self.cycle[2])},
            "verdict": if self.passed() { "pass" } else { "fail" },
        })
    }

    /// Every cycle as CSV: `t, phase`, then per joint `q_d, qd_d, q, qd, tau, tau_model,
    /// current` (J1…J5, raw convention, SI).
    #[must_use]
    pub fn csv(&self) -> String {
        let mut s = String::from("t,phase");
        for name in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
            for j in 1..=JOINT_COUNT {
                let _ = write!(s, ",{name}{j}");
            }
        }
        s.push('\n');
        for x in &self.samples {
            let _ = write!(s, "{:.3},{}", x.t, x.phase.name());
            for v in [
                &x.desired.q,
                &x.desired.qd,
                &x.q,
                &x.qd,
                &x.torques.total,
                &x.torques.model,
                &x.current,
            ] {
                for y in v {
                    let _ = write!(s, ",{y:e}");
                }
            }
            s.push('\n');
        }
        s
    }

    /// The plots of the track phase per tracked joint: desired against measured
    /// angle, the error, and the torques (commanded, model, controller): file name
    /// stem suffix and SVG.
    #[must_use]
    pub fn plots(&self) -> Vec<(String, String)> {
        let track: Vec<&Sample> = self
            .samples
            .iter()
            .filter(|s| s.phase == Phase::Track)
            .collect();
        // At most ~2000 points a line: every k-th sample.
        let every = track.len().div_ceil(2000).max(1);
        let picked: Vec<&Sample> = track.iter().step_by(every).copied().collect();
        let x: Vec<f64> = picked.iter().map(|s| s.t).collect();
        let mut out = Vec::new();
        for r in &self.joints {
            let j = r.joint.index();
            let series = |f: &dyn Fn(&Sample) -> f64| picked.iter().map(|s| f(s)).collect();
            let chart = |title: String, lines: Vec<Line>, symmetric| Chart {
                title,
                x: x.clone(),
                x_label: "t (s)".into(),
                lines,
                symmetric,
            };
            out.push((
                format!("{}-position", r.joint),
                chart(
                    format!("{}: angle (rad)", r.joint),
                    vec![
                        Line::new("desired", "black", series(&|s| s.desired.q[j])),
                        Line::new("measured", "blue", series(&|s| s.q[j])),
                    ],
                    false,
                )
                .svg(),
            ));
            out.push((
                format!("{}-error", r.joint),
                chart(
                    format!("{}: error q_d − q (rad)", r.joint),
                    vec![Line::new(
                        "error",
                        "red",
                        series(&|s| s.desired.q[j] - s.q[j]),
                    )],
                    true,
                )
                .svg(),
            ));
            out.push((
                format!("{}-torque", r.joint),
                chart(
                    format!("{}: torque (N·m)", r.joint),
                    vec![
                        Line::new("total", "black", series(&|s| s.torques.total[j])),
                        Line::new("model", "green", series(&|s| s.torques.model[j])),
                        Line::new("controller", "orange", series(&|s| s.torques.controller[j])),
                    ],
                    false,
                )
                .svg(),
            ));
        }
        out
    }

    /// The report as Markdown: `title`, `context` (how it was run), the errors and the
    /// torque split per tracked joint, faults, cycle timing, and the plots as images
    /// `plots` (file names in [`plots`](Self::plots)' order) when given.
    #[must_use]
    pub fn to_markdown(&self, title: &str, context: &str, plots: Option<&[String]>) -> String {
        format!("# {title}\n\n{context}\n\n{}", self.body(plots, true))
    }

    /// [`to_markdown`](Self::to_markdown) without the title and the context: the
    /// verdict, the tables, the faults, the cycle timing when `timing` (it differs from
    /// run to run, the rest does not on the emulated arm) and the plots.
    #[must_use]
    pub fn body(&self, plots: Option<&[String]>, timing: bool) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Verdict: **{}** (tolerance {} rad; {} of {} track cycles run; {}).\n",
            if self.passed() { "pass" } else { "fail" },
            self.tolerance,
            self.track_cycles,
            self.planned_track_cycles,
            if self.faults.is_empty() {
                "no fault".to_string()
            } else {
                format!("{} fault(s)", self.faults.len())
            }
        );
        s.push_str(&self.error_table());
        let _ = writeln!(
            s,
            "\nThe torque split over the track phase (RMS, N·m): what the model gives without feedback, what the feedback adds, the friction compensation; and the largest torque commanded.\n\n| joint | model | controller | friction | max abs τ |\n|---|---|---|---|---|"
        );
        for j in &self.joints {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                j.joint,
                four_places(j.rms_torque[0]),
                four_places(j.rms_torque[1]),
                four_places(j.rms_torque[2]),
                four_places(j.max_torque)
            );
        }
        if !self.faults.is_empty() || self.interrupted {
            let _ = writeln!(s, "\n## Faults\n");
            for f in &self.faults {
                let _ = writeln!(s, "- {f}");
            }
            if self.interrupted {
                let _ = writeln!(s, "- stopped by the operator");
            }
        }
        let _ = writeln!(s, "\n{} cycles.", self.cycles);
        if timing {
            let _ = writeln!(
                s,
                "\n{}",
                timing_table("controller compute", &self.compute, &self.cycle)
            );
        }
        if let Some(files) = plots {
            let _ = writeln!(s, "\n## Plots (track phase)\n");
            for f in files {
                let _ = writeln!(s, "![{f}]({f})");
            }
        }
        s
    }

    /// The errors per tracked joint as a Markdown table (mrad).
    #[must_use]
    pub fn error_table(&self) -> String {
        let mut s =
            String::from("| joint | max abs error (mrad) | RMS error (mrad) |\n|---|---|---|\n");
        for j in &self.joints {
            let _ = writeln!(
                s,
                "| {} | {:.2} | {:.2} |",
                j.joint,
                1e3 * j.max_abs_error,
                1e3 * j.rms_error
            );
        }
        s
    }
}

/// What [`tune`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct Tuned {
    /// The gains.
    pub gains: Gains,
    /// Their score: the sum over the tuned joints of the largest |error| \[rad\].
    pub score: f64,
    /// The start gains' score.
    pub initial_score: f64,
    /// Every accepted step: the joint, the gain, the factor, the score after it.
    pub steps: Vec<(ArmJoint, &'static str, f64, f64)>,
    /// How many runs the search made.
    pub runs: usize,
}

/// A run's score for tuning: the sum of the tuned joints' largest |error|, infinite
/// when a fault stopped it or the track phase did not finish.
fn score(outcome: &Outcome) -> f64 {
    if !outcome.faults.is_empty() || outcome.track_cycles < outcome.planned_track_cycles {
        return f64::INFINITY;
    }
    outcome.joints.iter().map(|j| j.max_abs_error).sum()
}

/// Tunes the cascade's gains of `joints` from `start` by the procedure of
/// docs/tracking.md §"Tuning": coordinate search on a logarithmic grid. For each joint
/// in turn and each of its four gains (position kp, ki; velocity kp, ki), the gain is
/// multiplied and divided by 1.5; a change is kept when the tracking check `evaluate`
/// runs with it scores at least 2 % lower (the score: the sum of the joints' largest
/// |error|, infinite with a fault). Rounds repeat until one keeps nothing, at most
/// `rounds`.
///
/// # Errors
/// The first [`SessionError`] of `evaluate`.
pub fn tune(
    start: Gains,
    joints: &[ArmJoint],
    rounds: usize,
    mut evaluate: impl FnMut(&Gains) -> Result<Outcome, SessionError>,
) -> Result<Tuned, SessionError> {
    let mut gains = start;
    let mut best = score(&evaluate(&gains)?);
    let initial_score = best;
    let mut runs = 1;
    let mut steps = Vec::new();
    for _ in 0..rounds {
        let mut improved = false;
        for &joint in joints {
            for which in ["position kp", "position ki", "velocity kp", "velocity ki"] {
                for factor in [1.5, 1.0 / 1.5] {
                    let mut candidate = gains.clone();
                    let g = &mut candidate.joint[joint.index()];
                    let slot = match which {
                        "position kp" => &mut g.position.kp,
                        "position ki" => &mut g.position.ki,
                        "velocity kp" => &mut g.velocity.kp,
                        _ => &mut g.velocity.ki,
                    };
                    *slot *= factor;
                    let s = score(&evaluate(&candidate)?);
                    runs += 1;
                    if s < 0.98 * best {
                        best = s;
                        gains = candidate;
                        steps.push((joint, which, factor, s));
                        improved = true;
                        break;
                    }
                }
            }
        }
        if !improved {
            break;
        }
    }
    Ok(Tuned {
        gains,
        score: best,
        initial_score,
        steps,
        runs,
    })
}
