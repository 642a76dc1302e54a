//! `semdyn gravcomp`: verified gravity compensation. The controller's model is
//! checked as `semdyn check` does (the table printed; an unverified model is refused
//! with the reason), the arm brought up (the in-process emulated arm by default, or
//! EtherCAT on an interface), then every cycle `g(q)` through the safety layer until
//! the duration ends, Ctrl-C, or a fault; the report goes to `reports/`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use semdyn::bus::arm::ArmBus;
use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::control::gravcomp::{
    GravityCompensation, ModelAngles, RunOptions, RunReport, four_places, run_with,
};
use semdyn::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, ArmFault, YoubotArm};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::{Joint, RawAngles};

use super::CliError;
use super::emulate::FirmwareChoice;

/// Which bus.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BusChoice {
    /// The emulated arm in this process (no hardware, no privileges).
    Emulated,
    /// EtherCAT on `--iface` (the real arm, or `semdyn emulate` on a veth end).
    Ethercat,
}

/// The emulated arm's start pose, as offsets from the candle (raw angles).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PoseChoice {
    /// Straight up.
    Candle,
    /// J2 leaning 0.5 rad.
    Lean,
    /// J2 −0.5, J3 +0.5 rad.
    Bend,
    /// J1 +0.5, J2 +0.3, J3 −0.6, J4 +0.4 rad.
    Reach,
    /// J2 +0.6, J3 −1.0, J4 +0.8, J5 +0.5 rad.
    Fold,
}

impl PoseChoice {
    fn offsets(self) -> [f64; 5] {
        match self {
            PoseChoice::Candle => [0.0; 5],
            PoseChoice::Lean => [0.0, 0.5, 0.0, 0.0, 0.0],
            PoseChoice::Bend => [0.0, -0.5, 0.5, 0.0, 0.0],
            PoseChoice::Reach => [0.5, 0.3, -0.6, 0.4, 0.0],
            PoseChoice::Fold => [0.0, 0.6, -1.0, 0.8, 0.5],
        }
    }
}

/// The torque limit set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum LimitChoice {
    /// The thesis's "existing" τ_max (URDF efforts).
    Existing,
    /// The thesis's "new" τ_max (nominal torque × gear reduction).
    New,
}

/// The joint-angle convention of the controller's model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AnglesChoice {
    /// Store angles, zero at the candle (the store model).
    Store,
    /// Raw driver angles, zero at the stops (youbot_description).
    Raw,
}

/// The options of `semdyn gravcomp`.
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The controller's model.
    #[arg(long, default_value = "models/youbot/store.urdf")]
    pub model: PathBuf,
    /// The joint-angle convention of the controller's model: store (zero at the
    /// candle) or raw (zero at the stops, as youbot_description).
    #[arg(long, value_enum, default_value_t = AnglesChoice::Store)]
    pub model_angles: AnglesChoice,
    /// The bus.
    #[arg(long, value_enum, default_value_t = BusChoice::Emulated)]
    pub bus: BusChoice,
    /// The interface for `--bus ethercat`.
    #[arg(long)]
    pub iface: Option<String>,
    /// How long, in seconds (virtual time on the emulated arm).
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// The emulated arm's start pose.
    #[arg(long, value_enum, default_value_t = PoseChoice::Candle)]
    pub pose: PoseChoice,
    /// The emulated arm's "true" model (default: the store model), to simulate
    /// model error.
    #[arg(long)]
    pub plant: Option<PathBuf>,
    /// Every link of the emulated arm's model this many times as dense (mass, first
    /// moment and inertia): 1.1 is a plant 10 % heavier than the controller thinks.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub plant_scale: f64,
    /// Inject a fault into the emulated arm: over-current, ethercat-timeout, i2t,
    /// encoder-jump, working-counter, safe-op, lost-reply, late-reply or
    /// frozen-inputs.
    #[arg(long)]
    pub inject: Option<ArmFault>,
    /// When to inject it, in seconds of virtual time (default: half the duration).
    #[arg(long)]
    pub inject_at: Option<f64>,
    /// The joint (1 to 5) a joint fault is injected on.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(1..=5))]
    pub inject_joint: u8,
    /// The emulated joints' firmware.
    #[arg(long, value_enum, default_value_t = FirmwareChoice::V200)]
    pub firmware: FirmwareChoice,
    /// The torque limit set of the safety layer.
    #[arg(long, value_enum, default_value_t = LimitChoice::Existing)]
    pub torque_limits: LimitChoice,
    /// Where to write the report.
    #[arg(long, default_value = "reports/gravcomp.md")]
    pub report: PathBuf,
}

/// The youBot arm's last link.
const ARM_TIP: &str = "arm_link_5";

/// Set by Ctrl-C.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_interrupt(_: libc::c_int) {
    INTERRUPTED.store(true, Ordering::Relaxed);
}

#[allow(unsafe_code)]
fn catch_ctrl_c() {
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe; the
    // function pointer has the C signature `signal` expects.
    unsafe {
        let _ = libc::signal(
            libc::SIGINT,
            on_interrupt as extern "C" fn(libc::c_int) as libc::sighandler_t,
        );
    }
}

pub fn run_gravcomp(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    if !(opt.duration.is_finite() && opt.duration > 0.0 && opt.duration <= 86_400.0) {
        writeln!(
            out,
            "semdyn gravcomp: --duration {} s is not a duration between 0 and a day",
            opt.duration
        )?;
        return Ok(2);
    }
    let cycles = (opt.duration * 1000.0).round() as usize;
    // The fault to inject: what, on which joint, before which cycle.
    let injection = match opt.inject {
        None => None,
        Some(_) if opt.bus != BusChoice::Emulated => {
            writeln!(
                out,
                "semdyn gravcomp: --inject needs --bus emulated (faults are injected into the emulated arm)"
            )?;
            return Ok(2);
        }
        Some(fault) => {
            let at = opt.inject_at.unwrap_or(opt.duration / 2.0);
            if !(at.is_finite() && at >= 0.0 && at < opt.duration) {
                writeln!(
                    out,
                    "semdyn gravcomp: --inject-at {at} s is not within the run's {} s",
                    opt.duration
                )?;
                return Ok(2);
            }
            let joint = Joint::from_index(usize::from(opt.inject_joint) - 1).unwrap_or(Joint::J3);
            Some((fault, joint, (at * 1000.0).round() as usize))
        }
    };
    if !(opt.plant_scale.is_finite() && opt.plant_scale > 0.0) {
        writeln!(
            out,
            "semdyn gravcomp: --plant-scale {} is not a positive factor",
            opt.plant_scale
        )?;
        return Ok(2);
    }
    // 1. Verify the controller's model; refuse an unverified one.
    let verdict = super::check::run(
        &super::check::Options {
            path: opt.model.clone(),
            format: None,
            json: false,
            states: 2000,
            seed: 1,
            inject_fault: None,
        },
        out,
    )?;
    if verdict != 0 {
        writeln!(
            out,
            "semdyn gravcomp: refusing to start: {} is {} (see above); gravity compensation runs only on a verified model",
            opt.model.display(),
            if verdict == 2 {
                "unreadable"
            } else {
                "not verified"
            }
        )?;
        return Ok(verdict);
    }
    let read = |p: &Path| {
        semdyn::formats::read(p, None).map_err(|error| CliError::Model {
            path: p.to_path_buf(),
            error,
        })
    };
    let mut model = read(&opt.model)?;
    // A whole youBot description (gripper fingers included): the arm is the chain to
    // its last link.
    if model.dof() > 5 && model.link_id(ARM_TIP).is_some() {
        model = model.chain_to(ARM_TIP).map_err(|e| {
            CliError::device(format!("the arm chain of {}", opt.model.display()), e)
        })?;
        writeln!(
            out,
            "semdyn gravcomp: controlling the chain to {ARM_TIP} ({} joints)",
            model.dof()
        )?;
    }
    let offsets = CandleOffsets::quick_reference();
    let angles = match opt.model_angles {
        AnglesChoice::Store => ModelAngles::Store,
        AnglesChoice::Raw => ModelAngles::Raw,
    };
    let controller = GravityCompensation::with_angles(&model, angles, offsets)
        .map_err(|e| CliError::device("the controller", e))?;
    let limits = SafetyLimits::youbot(match opt.torque_limits {
        LimitChoice::Existing => TorqueLimitSet::Existing,
        LimitChoice::New => TorqueLimitSet::New,
    });
    let firmware = JointFirmware::from(opt.firmware);
    catch_ctrl_c();
    // Lines for the report beyond the run's own.
    let mut notes: Vec<String> = Vec::new();
    // 2. The arm, 3. the loop.
    let (report, title) = match opt.bus {
        BusChoice::Emulated => {
            let candle = RawAngles::candle(&offsets);
            let pose = opt.pose.offsets();
            let q = core::array::from_fn(|k| candle.as_array()[k] + pose[k]);
            let mut config = ArmConfig::new(firmware)
                .pose(
                    RawAngles::try_new(q)
                        .map_err(|e| CliError::device("the emulated arm's pose", e))?,
                )
                .initialized()
                .time_per_cycle(Duration::from_millis(1));
            if let Some(p) = &opt.plant {
                config.model = Some(read(p)?);
            }
            if opt.plant_scale != 1.0 {
                let plant = match config.model.take() {
                    Some(m) => m,
                    None => semdyn::youbot::reference::store_model()
                        .map_err(|e| CliError::device("the store model", e))?,
                };
                config.model = Some(
                    plant
                        .with_inertia_scaled(opt.plant_scale)
                        .map_err(|e| CliError::device("the emulated arm's plant", e))?,
                );
            }
            let sim = Arc::new(Mutex::new(
                YoubotArm::new(config).map_err(|e| CliError::device("the emulated arm", e))?,
            ));
            let emulator = Arc::clone(&sim);
            let options = BringUpOptions {
                cycle_budget: Duration::from_secs(1),
                ..BringUpOptions::default()
            };
            let arm = EthercatArm::bring_up(InProcess::new(sim), options)
                .map_err(|e| CliError::device("the emulated arm's bring-up", e))?;
            writeln!(
                out,
                "semdyn gravcomp: the emulated arm ({firmware:?}, {:?} pose) is in OP after {:?}; {} s of virtual time",
                opt.pose, arm.bring_up_time, opt.duration
            )?;
            let mut injected = None;
            let inject = |k: usize| match injection {
                Some((fault, joint, at)) if k == at => {
                    injected = Some(match emulator.lock() {
                        Ok(mut arm) => fault.inject(&mut arm, joint).map_err(|e| e.to_string()),
                        Err(_) => Err("the emulated arm's lock is poisoned".to_string()),
                    });
                }
                _ => {}
            };
            let report = hold(
                arm,
                limits,
                &controller,
                RunOptions::free_running(cycles),
                inject,
            )?;
            let mut title = format!("Gravity compensation: emulated arm, {:?} pose", opt.pose);
            if opt.plant_scale != 1.0 {
                title += &format!(", plant inertia × {}", opt.plant_scale);
            }
            // What holding the end pose really takes: the plant's own g(q).
            let plant_g = emulator
                .lock()
                .ok()
                .and_then(|arm| arm.plant().lock().ok().and_then(|p| p.gravity().ok()));
            if let Some(g) = plant_g {
                notes.push(torque_error_table(&report, &g));
            }
            if let Some((fault, joint, at)) = injection {
                notes.push(injection_note(fault.describe(joint), at, &report, injected));
            }
            (report, title)
        }
        BusChoice::Ethercat => {
            #[cfg(target_os = "linux")]
            {
                let Some(iface) = &opt.iface else {
                    writeln!(out, "semdyn gravcomp: --bus ethercat needs --iface IF")?;
                    return Ok(2);
                };
                let wire = semdyn::bus::raw_socket::RawSocket::open(iface).map_err(|e| {
                    CliError::device(iface.to_string(), e).with_hint(
                        "an AF_PACKET socket needs CAP_NET_RAW: root, setcap, or unshare -Urn",
                    )
                })?;
                let mut arm = EthercatArm::bring_up(wire, BringUpOptions::default())
                    .map_err(|e| CliError::device(format!("the arm's bring-up on {iface}"), e))?;
                writeln!(
                    out,
                    "semdyn gravcomp: the arm on {iface} is in OP after {:?}; commutating",
                    arm.bring_up_time
                )?;
                let _ = arm
                    .initialise_commutation(5000)
                    .map_err(|e| CliError::device("the arm's commutation", e))?;
                let report = hold(
                    arm,
                    limits,
                    &controller,
                    RunOptions::at_1khz(cycles),
                    |_| (),
                )?;
                (report, format!("Gravity compensation: EtherCAT on {iface}"))
            }
            #[cfg(not(target_os = "linux"))]
            {
                writeln!(
                    out,
                    "semdyn gravcomp: --bus ethercat needs Linux (AF_PACKET)"
                )?;
                return Ok(2);
            }
        }
    };
    // 4. The report.
    let invocation: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let mut text = format!(
        "{}\nRun: `semdyn {}`.\n\nController model: `{}` ({:?} angles); torque limits: {:?}.\n",
        report.to_markdown(&title),
        invocation.join(" "),
        opt.model.display(),
        opt.model_angles,
        opt.torque_limits
    );
    for n in notes {
        text += &format!("\n{n}\n");
    }
    if let Some(dir) = opt.report.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&opt.report, &text)?;
    writeln!(out, "{text}")?;
    writeln!(
        out,
        "semdyn gravcomp: report written to {}",
        opt.report.display()
    )?;
    Ok(u8::from(report.fault.is_some()))
}

/// The loop behind the safety layer (`before_cycle` called before each cycle),
/// then the bus closed.
fn hold<B: ArmBus>(
    arm: B,
    limits: SafetyLimits,
    controller: &GravityCompensation,
    options: RunOptions,
    before_cycle: impl FnMut(usize),
) -> Result<RunReport, CliError> {
    let mut layer =
        SafetyLayer::new(arm, limits).map_err(|e| CliError::device("the safety limits", e))?;
    let report = run_with(&mut layer, controller, &options, &INTERRUPTED, before_cycle);
    // Closing is best effort: the report is what matters now.
    let _ = layer.into_bus().close();
    Ok(report)
}

/// The report's line on an injected fault: what, when, and how the run ended.
fn injection_note(
    what: String,
    at: usize,
    report: &RunReport,
    injected: Option<Result<(), String>>,
) -> String {
    let when = format!(
        "{what}, injected at {:.3} s (before cycle {at})",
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
fn torque_error_table(report: &RunReport, plant_g: &[f64; 5]) -> String {
    let mut t = String::from(
        "Torque error: what the emulated plant needs to hold its end pose (its own g(q)) against the mean torque commanded.\n\n| joint | plant's g(q_end) (N·m) | mean τ − plant's g (N·m) |\n|---|---|---|",
    );
    for (j, g) in plant_g.iter().enumerate() {
        t += &format!(
            "\n| J{} | {} | {} |",
            j + 1,
            four_places(*g),
            four_places(report.mean_torque[j] - g)
        );
    }
    t
}
