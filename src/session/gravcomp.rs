//! A gravity-compensation run: the arm brought up (the in-process emulated arm, or
//! EtherCAT on an interface), `g(q)` of a verified model every cycle through the
//! safety layer until the run's cycles have passed, the stop flag is set, or a fault
//! trips the layer; then the report.
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use semdyn::session::arm::{Arm, EmulatedArm};
//! use semdyn::session::gravcomp::{Plan, run};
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

#[cfg(target_os = "linux")]
use super::arm::bring_up_ethercat;
use super::arm::{Arm, Event, Injection, InjectionFailed, SessionError, bring_up_emulated};
use crate::bus::ArmBus;
use crate::control::gravcomp::{
    GravityCompensation, ModelAngles, RunOptions, RunReport, four_places, run_with,
};
use crate::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use crate::model::Model;
use crate::verify::Verified;
use crate::youbot::JOINT_COUNT;
use crate::youbot::angles::CandleOffsets;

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
            let (arm, emulator) = bring_up_emulated(e, &mut events)?;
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
        Arm::Ethercat { iface, identity } => ethercat(
            plan,
            iface,
            crate::bus::ethercat::BringUpOptions {
                identity: *identity,
                ..crate::bus::ethercat::BringUpOptions::default()
            },
            controller,
            limits,
            stop,
            events,
        ),
    }
}

#[cfg(target_os = "linux")]
#[allow(clippy::too_many_arguments)]
fn ethercat(
    plan: &Plan,
    iface: &str,
    options: crate::bus::ethercat::BringUpOptions,
    mut controller: GravityCompensation,
    limits: SafetyLimits,
    stop: &AtomicBool,
    mut events: impl FnMut(Event),
) -> Result<Outcome, SessionError> {
    let arm = bring_up_ethercat(iface, options, &mut events)?;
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
#[allow(clippy::too_many_arguments)]
fn ethercat(
    _: &Plan,
    _: &str,
    _: crate::bus::ethercat::BringUpOptions,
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
