//! A gravity-compensation run: the arm brought up (the in-process emulated arm, or
//! EtherCAT on an interface), `g(q)` of a verified model every cycle through the
//! safety layer until the run's cycles have passed, the stop flag is set, or a fault
//! trips the layer; then the report.
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use semdyn::session::gravcomp::{Arm, EmulatedArm, Plan, run};
//! use semdyn::verify::{VerifyOptions, verify};
//! use semdyn::youbot::RawAngles;
//! use semdyn::youbot::angles::CandleOffsets;
//!
//! let offsets = CandleOffsets::quick_reference();
//! let model = semdyn::youbot::reference::store_model()?;
//! let controller = verify(model, &VerifyOptions::default().states(20), |_| ())?;
//! let plan = Plan::new(controller, 200, Arm::Emulated(EmulatedArm::at(RawAngles::candle(&offsets))));
//! let outcome = run(&plan, &AtomicBool::new(false), |_| ())?;
//! assert!(outcome.report.fault.is_none(), "{:?}", outcome.report.fault);
//! assert_eq!(outcome.report.cycles, 200);
//! // The emulated plant's own g(q) at the end: the matched model's torque is right.
//! let plant_g = outcome.plant_gravity.expect("the emulated plant");
//! for j in 0..5 {
//!     assert!((outcome.report.mean_torque[j] - plant_g[j]).abs() < 1e-2);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt::Write as _;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::bus::ArmBus;
use crate::bus::BusError;
use crate::bus::ethercat::{BringUpOptions, EthercatArm};
use crate::control::LimitsError;
use crate::control::gravcomp::{
    GravityCompensation, ModelAngles, RunOptions, RunReport, four_places, run_with,
};
use crate::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use crate::model::{Model, ModelError};
use crate::sim::esc::sii::youbot::JointFirmware;
use crate::sim::in_process::InProcess;
use crate::sim::{ArmConfig, ArmFault, SimError, YoubotArm};
use crate::verify::Verified;
use crate::youbot::angles::CandleOffsets;
use crate::youbot::gravity::GravityError;
use crate::youbot::{ArmJoint, JOINT_COUNT, RawAngles};

/// What to run: the controller's verified model and how to read its angles, the
/// limits, how long, and on which arm.
#[derive(Debug)]
pub struct Plan {
    /// The controller's model (the arm's five joints), verified.
    pub controller: Verified<Model>,
    /// The joint-angle convention of the controller's model.
    pub angles: ModelAngles,
    /// The offsets between raw and store angles.
    pub offsets: CandleOffsets,
    /// The safety layer's torque limit set.
    pub limits: TorqueLimitSet,
    /// How many cycles of 1 ms.
    pub cycles: usize,
    /// `Some(n)`: keep every `n`th cycle in the report's log.
    pub log_every: Option<usize>,
    /// The arm.
    pub arm: Arm,
}

impl Plan {
    /// `cycles` cycles on `arm` with the controller model in store angles, the
    /// quick-reference candle offsets and the existing torque limits.
    pub fn new(controller: Verified<Model>, cycles: usize, arm: Arm) -> Plan {
        Plan {
            controller,
            angles: ModelAngles::Store,
            offsets: CandleOffsets::quick_reference(),
            limits: TorqueLimitSet::Existing,
            cycles,
            log_every: None,
            arm,
        }
    }
}

/// Which arm.
#[derive(Debug)]
pub enum Arm {
    /// The emulated arm in this process: each cycle advances its virtual time by
    /// 1 ms, so the run goes as fast as the machine.
    Emulated(EmulatedArm),
    /// EtherCAT on a network interface (the real arm, or `semdyn emulate` on a veth
    /// end), at 1 kHz of the wall clock, after the commutation is initialised.
    Ethercat {
        /// The interface.
        iface: String,
    },
}

/// The emulated arm of a run.
#[derive(Debug)]
pub struct EmulatedArm {
    /// The joints' firmware.
    pub firmware: JointFirmware,
    /// The start pose.
    pub pose: RawAngles,
    /// The arm's "true" model (`None`: the store model), to simulate model error.
    pub plant: Option<Box<Model>>,
    /// Every link of the plant this many times as dense (mass, first moment and
    /// inertia); 1 leaves it as it is.
    pub plant_scale: f64,
    /// A fault to inject during the run.
    pub injection: Option<Injection>,
}

impl EmulatedArm {
    /// The store-model arm with firmware 2.00 at `pose`, without a fault.
    pub fn at(pose: RawAngles) -> EmulatedArm {
        EmulatedArm {
            firmware: JointFirmware::V2_00,
            pose,
            plant: None,
            plant_scale: 1.0,
            injection: None,
        }
    }
}

/// A fault injected into the emulated arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Injection {
    /// What.
    pub fault: ArmFault,
    /// On which joint (for the joint faults).
    pub joint: ArmJoint,
    /// Before which cycle (0-based; cycle `k` starts at `k` ms).
    pub before_cycle: usize,
}

/// Why an injection did not happen.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum InjectionFailed {
    /// The emulator refused it.
    #[error(transparent)]
    Emulator(#[from] SimError),
    /// A thread panicked while holding the emulated arm.
    #[error("the emulated arm's lock is poisoned")]
    Poisoned,
}

/// What the run says while it runs.
#[derive(Debug)]
#[non_exhaustive]
pub enum Event {
    /// The arm is in OP.
    InOp {
        /// How long the bring-up took.
        after: Duration,
    },
    /// The commutation of the real arm's motors is being initialised.
    Commutating,
}

/// Why a run could not start.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SessionError {
    /// The controller refuses the model.
    #[error("the controller: {0}")]
    Controller(#[from] GravityError),
    /// The safety limits are inconsistent.
    #[error("the safety limits: {0}")]
    Limits(#[from] LimitsError),
    /// The emulated arm's plant model cannot be made.
    #[error("the emulated arm's plant: {0}")]
    Plant(#[from] ModelError),
    /// The store model (the default plant) cannot be read.
    #[error("the store model: {0}")]
    StoreModel(#[from] crate::formats::FormatError),
    /// The emulated arm cannot be built.
    #[error("the emulated arm: {0}")]
    Emulator(#[from] SimError),
    /// A raw socket cannot be opened on the interface.
    #[error(
        "interface {iface}: {source} (an AF_PACKET socket needs CAP_NET_RAW: root, setcap, or unshare -Urn)"
    )]
    Socket {
        /// The interface.
        iface: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The raw EtherCAT wire is Linux only.
    #[error("EtherCAT on an interface needs Linux (AF_PACKET)")]
    NoRawSocket,
    /// The arm does not come up, or its commutation fails.
    #[error("{stage}: {source}")]
    Bus {
        /// Which step ("bring-up", "commutation").
        stage: &'static str,
        /// Why.
        #[source]
        source: BusError,
    },
}

/// What a run did.
#[derive(Debug)]
pub struct Outcome {
    /// The loop's report: drift, torques, cycle times, the fault.
    pub report: RunReport,
    /// The emulated plant's own `g(q)` at the end of the run \[N·m, raw\]: what holding
    /// the end pose really takes (`None` on a real arm).
    pub plant_gravity: Option<[f64; JOINT_COUNT]>,
    /// The injected fault and whether injecting it worked (`None` inside: not
    /// reached).
    pub injection: Option<(Injection, Option<Result<(), InjectionFailed>>)>,
}

/// Runs `plan` until its cycles have passed, `stop` is set or a fault trips the
/// safety layer; `events` hears the bring-up. The bus is closed at the end.
///
/// # Errors
/// [`SessionError`] when the run cannot start: the controller, the limits, the
/// emulated arm, the interface or the bring-up. Faults during the run are not errors:
/// the [`Outcome`]'s report names them.
pub fn run(
    plan: &Plan,
    stop: &AtomicBool,
    mut events: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    let mut controller =
        GravityCompensation::with_angles(&plan.controller, plan.angles, plan.offsets)?;
    let limits = SafetyLimits::youbot(plan.limits);
    match &plan.arm {
        Arm::Emulated(e) => {
            let mut config = ArmConfig::new(e.firmware)
                .pose(e.pose)
                .initialized()
                .time_per_cycle(Duration::from_millis(1));
            config.model = e.plant.as_deref().cloned();
            if e.plant_scale != 1.0 {
                let plant = match config.model.take() {
                    Some(m) => m,
                    None => crate::youbot::reference::store_model()?,
                };
                config.model = Some(plant.with_inertia_scaled(e.plant_scale)?);
            }
            let sim = Arc::new(Mutex::new(YoubotArm::new(config)?));
            let emulator = Arc::clone(&sim);
            // In process there is no wire to wait for, but the emulator shares the
            // machine: a loaded machine must not time out the bring-up's EEPROM reads
            // or a cycle. The PDU timeout stays the real arm's, so that a late reply
            // injected into the emulator is one.
            let options = BringUpOptions {
                cycle_budget: Duration::from_secs(1),
                eeprom_timeout: Duration::from_secs(2),
                ..BringUpOptions::default()
            };
            let arm = EthercatArm::bring_up(InProcess::new(sim), options).map_err(|source| {
                SessionError::Bus {
                    stage: "the emulated arm's bring-up",
                    source,
                }
            })?;
            events(Event::InOp {
                after: arm.bring_up_time,
            });
            let mut injected = None;
            let inject = |k: usize| match e.injection {
                Some(i) if k == i.before_cycle => {
                    injected = Some(match emulator.lock() {
                        Ok(mut arm) => i.fault.inject(&mut arm, i.joint).map_err(Into::into),
                        Err(_) => Err(InjectionFailed::Poisoned),
                    });
                }
                _ => {}
            };
            let report = hold(
                arm,
                limits,
                &mut controller,
                run_options(RunOptions::free_running(plan.cycles), plan.log_every),
                stop,
                inject,
            )?;
            let plant_gravity = emulator
                .lock()
                .ok()
                .and_then(|arm| arm.plant().lock().ok().and_then(|p| p.gravity().ok()));
            Ok(Outcome {
                report,
                plant_gravity,
                injection: e.injection.map(|i| (i, injected)),
            })
        }
        Arm::Ethercat { iface } => ethercat(plan, iface, controller, limits, stop, events),
    }
}

#[cfg(target_os = "linux")]
fn ethercat(
    plan: &Plan,
    iface: &str,
    mut controller: GravityCompensation,
    limits: SafetyLimits,
    stop: &AtomicBool,
    mut events: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    let wire =
        crate::bus::raw_socket::RawSocket::open(iface).map_err(|source| SessionError::Socket {
            iface: iface.to_string(),
            source,
        })?;
    let mut arm = EthercatArm::bring_up(wire, BringUpOptions::default()).map_err(|source| {
        SessionError::Bus {
            stage: "the arm's bring-up",
            source,
        }
    })?;
    events(Event::InOp {
        after: arm.bring_up_time,
    });
    events(Event::Commutating);
    let _ = arm
        .initialise_commutation(5000)
        .map_err(|source| SessionError::Bus {
            stage: "the arm's commutation",
            source,
        })?;
    let report = hold(
        arm,
        limits,
        &mut controller,
        run_options(RunOptions::at_1khz(plan.cycles), plan.log_every),
        stop,
        |_| (),
    )?;
    Ok(Outcome {
        report,
        plant_gravity: None,
        injection: None,
    })
}

#[cfg(not(target_os = "linux"))]
fn ethercat(
    _: &Plan,
    _: &str,
    _: GravityCompensation,
    _: SafetyLimits,
    _: &AtomicBool,
    _: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    Err(SessionError::NoRawSocket)
}

/// The loop behind the safety layer (`before_cycle` called before each cycle),
/// then the bus closed.
fn hold<B: ArmBus>(
    arm: B,
    limits: SafetyLimits,
    controller: &mut GravityCompensation,
    options: RunOptions,
    stop: &AtomicBool,
    before_cycle: impl FnMut(usize),
) -> Result<RunReport, SessionError> {
    let mut layer = SafetyLayer::new(arm, limits)?;
    let report = run_with(&mut layer, controller, &options, stop, before_cycle);
    // Closing is best effort: the report is what matters now.
    let _ = layer.into_bus().close();
    Ok(report)
}

/// `o` keeping every `n`th cycle when `log_every` says so.
fn run_options(o: RunOptions, log_every: Option<usize>) -> RunOptions {
    match log_every {
        Some(n) => o.logging_every(n),
        None => o,
    }
}

impl Outcome {
    /// The report as Markdown: the run's table under `title`, then `context` (how it
    /// was run, which model), then the torque error against the emulated plant and
    /// what became of an injected fault.
    pub fn to_markdown(&self, title: &str, context: &str) -> String {
        let mut text = format!("{}\n{context}\n", self.report.to_markdown(title));
        if let Some(g) = &self.plant_gravity {
            let _ = write!(text, "\n{}\n", torque_error_table(&self.report, g));
        }
        if let Some((injection, injected)) = &self.injection {
            let _ = write!(
                text,
                "\n{}\n",
                injection_note(injection, &self.report, injected.as_ref())
            );
        }
        text
    }
}

/// The report's line on an injected fault: what, when, and how the run ended.
fn injection_note(
    injection: &Injection,
    report: &RunReport,
    injected: Option<&Result<(), InjectionFailed>>,
) -> String {
    let at = injection.before_cycle;
    let when = format!(
        "{}, injected at {:.3} s (before cycle {at})",
        injection.fault.describe(injection.joint),
        at as f64 / 1000.0
    );
    match (injected, &report.fault) {
        (None, _) => format!(
            "Fault injection: {when}: not reached (the run ended at cycle {}).",
            report.cycles
        ),
        (Some(Err(e)), _) => format!("Fault injection: {when}: failed: {e}."),
        (Some(Ok(())), Some(fault)) => format!(
            "Fault injection: {when}. The safety layer stopped the run {} cycle(s) later, in the safe state (zero velocity on every joint): {fault}.",
            report.cycles.saturating_sub(at)
        ),
        (Some(Ok(())), None) => format!(
            "Fault injection: {when}. The safety layer did not trip: the run went on to its end ({} cycles).",
            report.cycles
        ),
    }
}

/// The emulated plant's own g(q) at the end of the run against the mean torque
/// commanded: the controller model's torque error.
fn torque_error_table(report: &RunReport, plant_g: &[f64; JOINT_COUNT]) -> String {
    let mut t = String::from(
        "Torque error: what the emulated plant needs to hold its end pose (its own g(q)) against the mean torque commanded.\n\n| joint | plant's g(q_end) (N·m) | mean τ − plant's g (N·m) |\n|---|---|---|",
    );
    for (j, g) in plant_g.iter().enumerate() {
        let _ = write!(
            t,
            "\n| J{} | {} | {} |",
            j + 1,
            four_places(*g),
            four_places(report.mean_torque[j] - g)
        );
    }
    t
}
