//! Gravity compensation: every cycle, the joint torques `g(q)` of the controller's
//! model at the angles just read, through the [`SafetyLayer`] to the bus.
//!
//! The model is in store angles (the youBot model convention); the bus speaks raw
//! angles and torques. [`raw_gravity`] does the conversion through the candle
//! offsets and the direction signs, and the bus turns torques into motor currents
//! (kt and gear reduction, per joint).
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use std::sync::{Arc, Mutex};
//! use std::time::Duration;
//! use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
//! use semdyn::sim::in_process::InProcess;
//! use semdyn::control::gravcomp::{GravityCompensation, RunOptions, run};
//! use semdyn::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
//! use semdyn::sim::esc::sii::youbot::JointFirmware;
//! use semdyn::sim::{ArmConfig, YoubotArm};
//! use semdyn::youbot::RawAngles;
//! use semdyn::youbot::angles::CandleOffsets;
//! use semdyn::verify::{VerifyOptions, verify};
//!
//! let offsets = CandleOffsets::quick_reference();
//! let config = ArmConfig::new(JointFirmware::V2_00)
//!     .pose(RawAngles::candle(&offsets))
//!     .initialized()
//!     .time_per_cycle(Duration::from_millis(1));
//! let sim = Arc::new(Mutex::new(YoubotArm::new(config)?));
//! // Generous budgets: the emulator shares the machine with whatever else runs.
//! let options = BringUpOptions {
//!     cycle_budget: Duration::from_secs(1),
//!     pdu_timeout: Duration::from_secs(2),
//!     ..Default::default()
//! };
//! let arm = EthercatArm::bring_up(InProcess::new(sim), options)?;
//! let mut layer = SafetyLayer::new(arm, SafetyLimits::youbot(TorqueLimitSet::Existing))?;
//! // The controller takes only a model the verifier passed.
//! let model = verify(semdyn::youbot::reference::store_model()?, &VerifyOptions::default().states(20), |_| ())?;
//! let mut controller = GravityCompensation::new(&model, offsets)?;
//! // 0.2 s of virtual time: the arm stays where it is.
//! let report = run(&mut layer, &mut controller, &RunOptions::free_running(200), &AtomicBool::new(false));
//! assert!(report.fault.is_none(), "{:?}", report.fault);
//! assert!(report.max_drift.iter().all(|d| *d < 1e-3), "{:?}", report.max_drift);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::bus::{ArmBus, ArmState};
use crate::dynamics::{DynamicsEngine, TypedEngine, Workspace};
use crate::model::Model;
use crate::verify::Verified;
use crate::youbot::JOINT_COUNT;
use crate::youbot::angles::{CandleOffsets, Store};
use crate::youbot::gravity::{GravityError, raw_gravity};
use crate::youbot::{JointTorques, Raw};

use super::error::{RunFault, Trip};
use super::safety::SafetyLayer;

pub use crate::youbot::angles::ModelAngles;

/// The gravity-compensating controller: the model's `g(q)` in raw torques, computed
/// in a workspace allocated once (a cycle allocates nothing).
#[derive(Debug)]
pub struct GravityCompensation {
    engine: TypedEngine,
    workspace: Workspace,
    offsets: CandleOffsets,
    angles: ModelAngles,
}

impl GravityCompensation {
    /// The controller for `model` in store angles, with `offsets` between the raw and
    /// the store convention. The model must have passed the verifier
    /// ([`verify`](crate::verify::verify)): an unverified model does not compile here.
    ///
    /// # Errors
    /// [`GravityError::Dof`] unless the model has the arm's five joints.
    pub fn new(model: &Verified<Model>, offsets: CandleOffsets) -> Result<Self, GravityError> {
        Self::with_angles(model, ModelAngles::Store, offsets)
    }

    /// The controller for the verified `model` whose joint angles are in `angles`.
    ///
    /// # Errors
    /// [`GravityError::Dof`] unless the model has the arm's five joints.
    pub fn with_angles(
        model: &Verified<Model>,
        angles: ModelAngles,
        offsets: CandleOffsets,
    ) -> Result<Self, GravityError> {
        let engine = TypedEngine::new(model);
        if engine.dof() != JOINT_COUNT {
            return Err(GravityError::Dof { dof: engine.dof() });
        }
        Ok(GravityCompensation {
            workspace: engine.workspace(),
            engine,
            offsets,
            angles,
        })
    }

    /// The torques that hold the arm at the angles of `state` \[N·m, raw\].
    ///
    /// # Errors
    /// [`GravityError`] for a non-finite angle.
    pub fn torques(&mut self, state: &ArmState) -> Result<JointTorques<Raw>, GravityError> {
        let q = state.positions()?;
        let (engine, ws) = (&self.engine, &mut self.workspace);
        let g = match self.angles {
            ModelAngles::Store => raw_gravity::<Store>(engine, ws, &self.offsets, &q),
            ModelAngles::Raw => raw_gravity::<Raw>(engine, ws, &self.offsets, &q),
        }?;
        Ok(g)
    }
}

/// How long and how fast to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOptions {
    /// How many cycles.
    pub cycles: usize,
    /// `Some(period)`: each cycle starts on its period of the wall clock (the real
    /// arm, or an emulator on an interface). `None`: as fast as the bus answers (an
    /// in-process emulator whose time moves per cycle).
    pub period: Option<Duration>,
    /// `Some(n)`: every `n`th cycle's angles, velocities and commanded torques are kept
    /// in [`RunReport::log`] (room for them is made before the loop).
    pub log_every: Option<usize>,
}

impl RunOptions {
    /// The same options, keeping every `n`th cycle in the report's log.
    #[must_use]
    pub fn logging_every(self, n: usize) -> Self {
        RunOptions {
            log_every: Some(n.max(1)),
            ..self
        }
    }

    /// `cycles` cycles as fast as the bus answers.
    #[must_use]
    pub fn free_running(cycles: usize) -> Self {
        RunOptions {
            cycles,
            period: None,
            log_every: None,
        }
    }

    /// `cycles` cycles at 1 kHz of the wall clock.
    #[must_use]
    pub fn at_1khz(cycles: usize) -> Self {
        RunOptions {
            cycles,
            period: Some(Duration::from_millis(1)),
            log_every: None,
        }
    }
}

/// What a run did: drift, torques, cycle times, the fault that stopped it.
#[derive(Clone, Debug)]
pub struct RunReport {
    /// Cycles completed.
    pub cycles: usize,
    /// The angles at the start (the first state read) \[rad, raw\].
    pub start: [f64; JOINT_COUNT],
    /// The angles at the end \[rad, raw\].
    pub end: [f64; JOINT_COUNT],
    /// The largest |q − q_start| over the run, per joint \[rad\].
    pub max_drift: [f64; JOINT_COUNT],
    /// The mean torque commanded, per joint \[N·m\].
    pub mean_torque: [f64; JOINT_COUNT],
    /// The largest |torque| commanded, per joint \[N·m\].
    pub max_torque: [f64; JOINT_COUNT],
    /// The controller's compute time per cycle: p50, p99, max.
    pub compute: [Duration; 3],
    /// The whole cycle (compute, safety checks, bus exchange): p50, p99, max.
    pub cycle: [Duration; 3],
    /// What stopped the run early: the safety layer's trip, or the controller's error.
    pub fault: Option<RunFault>,
    /// Whether the operator stopped it.
    pub interrupted: bool,
    /// The logged cycles ([`RunOptions::log_every`]).
    pub log: Vec<LoggedCycle>,
}

/// One logged cycle: what the controller read and what it commanded (raw convention).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoggedCycle {
    /// The cycle (0-based).
    pub cycle: usize,
    /// The angles read \[rad, raw\].
    pub q: [f64; JOINT_COUNT],
    /// The velocities read \[rad/s, raw\].
    pub qd: [f64; JOINT_COUNT],
    /// The torques commanded \[N·m, raw direction\].
    pub torque: [f64; JOINT_COUNT],
}

/// Runs gravity compensation through `layer` until `options.cycles` have passed,
/// `stop` is set (Ctrl-C) or a fault trips the layer (the arm is then held at zero
/// velocity by the layer). Never panics; the report says what happened.
pub fn run<B: ArmBus>(
    layer: &mut SafetyLayer<B>,
    controller: &mut GravityCompensation,
    options: &RunOptions,
    stop: &AtomicBool,
) -> RunReport {
    run_with(layer, controller, options, stop, |_| ())
}

/// [`run`], calling `before_cycle(k)` before cycle `k` (0-based) is computed: the
/// place to inject a fault into an emulated arm at a chosen time, or to log.
pub fn run_with<B: ArmBus>(
    layer: &mut SafetyLayer<B>,
    controller: &mut GravityCompensation,
    options: &RunOptions,
    stop: &AtomicBool,
    mut before_cycle: impl FnMut(usize),
) -> RunReport {
    let mut report = RunReport {
        cycles: 0,
        start: [0.0; JOINT_COUNT],
        end: [0.0; JOINT_COUNT],
        max_drift: [0.0; JOINT_COUNT],
        mean_torque: [0.0; JOINT_COUNT],
        max_torque: [0.0; JOINT_COUNT],
        compute: [Duration::ZERO; 3],
        cycle: [Duration::ZERO; 3],
        fault: None,
        interrupted: false,
        log: Vec::with_capacity(options.log_every.map_or(0, |n| options.cycles / n + 1)),
    };
    // The first read, with no torque for one cycle.
    let mut state = match layer.torque_cycle(&JointTorques::zero()) {
        Ok(s) => s,
        Err(trip) => {
            report.fault = Some(trip.into());
            return report;
        }
    };
    report.start = state.joints.map(|j| j.position);
    let mut compute = Vec::with_capacity(options.cycles);
    let mut cycle = Vec::with_capacity(options.cycles);
    let mut sum = [0.0; JOINT_COUNT];
    let start = Instant::now();
    for k in 0..options.cycles {
        if stop.load(Ordering::Relaxed) {
            report.interrupted = true;
            break;
        }
        if let Some(period) = options.period {
            let due = start + period * u32::try_from(k).unwrap_or(u32::MAX);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
        before_cycle(k);
        let t0 = Instant::now();
        let torques = match controller.torques(&state) {
            Ok(t) => t,
            Err(e) => {
                let _ = layer.halt();
                report.fault = Some(e.into());
                break;
            }
        };
        compute.push(t0.elapsed());
        if options.log_every.is_some_and(|n| k % n == 0) {
            report.log.push(LoggedCycle {
                cycle: k,
                q: state.joints.map(|j| j.position),
                qd: state.joints.map(|j| j.velocity),
                torque: *torques.as_array(),
            });
        }
        let result: Result<ArmState, Trip> = layer.torque_cycle(&torques);
        cycle.push(t0.elapsed());
        match result {
            Ok(s) => state = s,
            Err(trip) => {
                report.fault = Some(trip.into());
                break;
            }
        }
        report.cycles += 1;
        for (j, (reading, &t)) in state.joints.iter().zip(torques.as_array()).enumerate() {
            let drift = (reading.position - report.start[j]).abs();
            report.max_drift[j] = report.max_drift[j].max(drift);
            sum[j] += t;
            report.max_torque[j] = report.max_torque[j].max(t.abs());
        }
    }
    report.end = state.joints.map(|j| j.position);
    if report.cycles > 0 {
        report.mean_torque = sum.map(|s| s / report.cycles as f64);
    }
    report.compute = percentiles(&mut compute);
    report.cycle = percentiles(&mut cycle);
    report
}

/// p50, p99 and max of `v` (zeros when empty), sorting it: what a run reports of its
/// cycle times.
///
/// ```
/// use std::time::Duration;
/// let mut v: Vec<Duration> = (1..=100).rev().map(Duration::from_micros).collect();
/// let [p50, p99, max] = semdyn::control::gravcomp::percentiles(&mut v);
/// assert_eq!((p50, p99, max), (Duration::from_micros(51), Duration::from_micros(99), Duration::from_micros(100)));
/// ```
pub fn percentiles(v: &mut [Duration]) -> [Duration; 3] {
    if v.is_empty() {
        return [Duration::ZERO; 3];
    }
    v.sort_unstable();
    let at = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    [at(0.5), at(0.99), v[v.len() - 1]]
}

impl RunReport {
    /// The report as Markdown: drift and torque per joint, cycle times, the fault.
    #[must_use]
    pub fn to_markdown(&self, title: &str) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(s, "# {title}\n");
        let _ = writeln!(
            s,
            "{} cycles{}; {}.\n",
            self.cycles,
            if self.interrupted {
                " (stopped by the operator)"
            } else {
                ""
            },
            match &self.fault {
                Some(f) => format!("stopped by a fault: {f}"),
                None => "no fault".to_string(),
            }
        );
        let _ = writeln!(
            s,
            "| joint | start (rad) | end (rad) | max drift (mrad) | mean τ (N·m) | max abs τ (N·m) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for j in 0..JOINT_COUNT {
            let _ = writeln!(
                s,
                "| J{} | {:.5} | {:.5} | {} | {} | {} |",
                j + 1,
                self.start[j],
                self.end[j],
                four_places(self.max_drift[j] * 1e3),
                four_places(self.mean_torque[j]),
                four_places(self.max_torque[j])
            );
        }
        let _ = writeln!(
            s,
            "\n{}",
            timing_table("compute g(q)", &self.compute, &self.cycle)
        );
        s
    }
}

/// A run's cycle times as a Markdown table: the controller's compute (`label`) and the
/// whole cycle, p50, p99 and max in µs.
#[must_use]
pub fn timing_table(label: &str, compute: &[Duration; 3], cycle: &[Duration; 3]) -> String {
    let us = |d: Duration| d.as_secs_f64() * 1e6;
    format!(
        "| cycle time (µs) | p50 | p99 | max |\n|---|---|---|---|\n| {label} | {:.2} | {:.2} | {:.2} |\n| whole cycle | {:.2} | {:.2} | {:.2} |",
        us(compute[0]),
        us(compute[1]),
        us(compute[2]),
        us(cycle[0]),
        us(cycle[1]),
        us(cycle[2]),
    )
}

/// `x` to four decimals, as the reports write torques and drifts: a value that rounds
/// to zero is written `0.0000` whatever its sign (a mean torque of −1e-17 is rounding,
/// not a direction), so a report does not change with the sign of a rounding error.
///
/// ```
/// use semdyn::control::gravcomp::four_places;
/// assert_eq!(four_places(-3e-17), "0.0000");
/// assert_eq!(four_places(-4.37021), "-4.3702");
/// ```
pub fn four_places(x: f64) -> String {
    let s = format!("{x:.4}");
    if s == "-0.0000" {
        "0.0000".to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::four_places;

    #[test]
    fn a_value_that_rounds_to_zero_is_written_without_a_sign() {
        assert_eq!(four_places(-1e-17), "0.0000");
        assert_eq!(four_places(1e-17), "0.0000");
        assert_eq!(four_places(-0.00006), "-0.0001");
        assert_eq!(four_places(-4.37021), "-4.3702");
    }
}
