//! `semdyn gravcomp`: the options into a [`Plan`] for
//! [`semdyn::session::gravcomp::run`], and what the run says printed. The controller's
//! model is verified first as `semdyn check` does (the table printed; an unverified
//! model is refused with the reason); the report goes to `reports/`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use semdyn::control::gravcomp::ModelAngles;
use semdyn::control::safety::TorqueLimitSet;
use semdyn::model::Model;
use semdyn::session::arm::{Arm, EmulatedArm, Event, Injection};
use semdyn::session::gravcomp::{Plan, run};
use semdyn::sim::ArmFault;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::verify::{Verified, verify};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::{ArmJoint, JOINT_COUNT, RawAngles};

use super::CliError;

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
pub enum HoldPose {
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

impl HoldPose {
    fn offsets(self) -> [f64; 5] {
        match self {
            HoldPose::Candle => [0.0; 5],
            HoldPose::Lean => [0.0, 0.5, 0.0, 0.0, 0.0],
            HoldPose::Bend => [0.0, -0.5, 0.5, 0.0, 0.0],
            HoldPose::Reach => [0.5, 0.3, -0.6, 0.4, 0.0],
            HoldPose::Fold => [0.0, 0.6, -1.0, 0.8, 0.5],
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
    /// The identity the arm on `--bus ethercat` must have.
    #[command(flatten)]
    pub identity: super::identity::IdentityArgs,
    /// How long, in seconds (virtual time on the emulated arm).
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// The emulated arm's start pose.
    #[arg(long, value_enum, default_value_t = HoldPose::Candle)]
    pub pose: HoldPose,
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
    #[arg(long, value_enum, default_value_t = JointFirmware::V2_00)]
    pub firmware: JointFirmware,
    /// The torque limit set of the safety layer.
    #[arg(long, value_enum, default_value_t = LimitChoice::Existing)]
    pub torque_limits: LimitChoice,
    /// Where to write the report.
    #[arg(long, default_value = "reports/gravcomp.md")]
    pub report: PathBuf,
    /// Write a log of the run here (CSV, the columns of `semdyn eval` and `semdyn
    /// diagnose`): per logged cycle the raw angles `q.<joint>`, velocities
    /// `qd.<joint>` and the commanded gravity torques `g.<joint>` (raw direction).
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Log every this many cycles.
    #[arg(long, default_value_t = 100, requires = "log")]
    pub log_every: usize,
}

/// The run's log as a table of states: raw angles, velocities, commanded torques.
fn log_csv(
    log: &[semdyn::control::gravcomp::LoggedCycle],
    context: &str,
) -> Result<String, semdyn::formats::table::TableError> {
    let joints: Vec<String> = (1..=5).map(|k| format!("arm_joint_{k}")).collect();
    let table = semdyn::formats::table::StateTable {
        rows: log
            .iter()
            .map(|c| semdyn::formats::table::StateRow {
                q: c.q.to_vec(),
                qd: c.qd.to_vec(),
                qdd: vec![0.0; 5],
                g: Some(c.torque.to_vec()),
                ..Default::default()
            })
            .collect(),
        joints,
    };
    let mut text = String::from(
        "# semdyn gravcomp log: raw angles (rad) and velocities (rad/s) read, gravity torques commanded (N·m, raw direction)\n",
    );
    for line in context.lines().filter(|l| !l.is_empty()) {
        text.push_str(&format!("# {line}\n"));
    }
    text.push_str(&table.to_csv()?);
    Ok(text)
}

/// The youBot arm's last link.
pub(super) const ARM_TIP: &str = "arm_link_5";

/// Set by Ctrl-C.
pub(super) static INTERRUPTED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_interrupt(_: libc::c_int) {
    INTERRUPTED.store(true, Ordering::Relaxed);
}

#[allow(unsafe_code)]
pub(super) fn catch_ctrl_c() {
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
            let joint =
                ArmJoint::from_index(usize::from(opt.inject_joint) - 1).unwrap_or(ArmJoint::J3);
            Some(Injection {
                fault,
                joint,
                before_cycle: (at * 1000.0).round() as usize,
            })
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
    let angles = match opt.model_angles {
        AnglesChoice::Store => ModelAngles::Store,
        AnglesChoice::Raw => ModelAngles::Raw,
    };
    let Some(controller) = verified_controller(&opt.model, "gravcomp", out)? else {
        return Ok(1);
    };
    let offsets = CandleOffsets::quick_reference();
    let arm = match opt.bus {
        BusChoice::Emulated => {
            let candle = RawAngles::candle(&offsets);
            let pose = opt.pose.offsets();
            let q = core::array::from_fn(|k| candle.as_array()[k] + pose[k]);
            let plant = match &opt.plant {
                Some(p) => Some(Box::new(read(p)?)),
                None => None,
            };
            Arm::Emulated(EmulatedArm {
                firmware: opt.firmware,
                pose: RawAngles::try_new(q)
                    .map_err(|e| CliError::device("the emulated arm's pose", e))?,
                plant,
                plant_scale: opt.plant_scale,
                injection,
                realism: semdyn::session::arm::PlantOptions::ideal(),
            })
        }
        BusChoice::Ethercat => {
            let Some(iface) = &opt.iface else {
                writeln!(out, "semdyn gravcomp: --bus ethercat needs --iface IF")?;
                return Ok(2);
            };
            let identity = match opt.identity.expected() {
                Ok(i) => i,
                Err(e) => {
                    writeln!(out, "semdyn gravcomp: {e}")?;
                    return Ok(2);
                }
            };
            Arm::Ethercat {
                iface: iface.clone(),
                identity,
            }
        }
    };
    let title = match (&arm, opt.plant_scale) {
        (Arm::Emulated(_), s) if s != 1.0 => format!(
            "Gravity compensation: emulated arm, {:?} pose, plant inertia × {s}",
            opt.pose
        ),
        (Arm::Emulated(_), _) => format!("Gravity compensation: emulated arm, {:?} pose", opt.pose),
        (Arm::Ethercat { iface, .. }, _) => format!("Gravity compensation: EtherCAT on {iface}"),
    };
    let plan = Plan {
        controller,
        angles,
        offsets,
        limits: match opt.torque_limits {
            LimitChoice::Existing => TorqueLimitSet::Existing,
            LimitChoice::New => TorqueLimitSet::New,
        },
        cycles,
        log_every: opt.log.as_ref().map(|_| opt.log_every),
        arm,
    };
    catch_ctrl_c();
    let mut said: Result<(), std::io::Error> = Ok(());
    let outcome = run(&plan, &INTERRUPTED, |event| {
        let line = match event {
            Event::InOp { after } => match &plan.arm {
                Arm::Emulated(e) => writeln!(
                    out,
                    "semdyn gravcomp: the emulated arm ({:?}, {:?} pose) is in OP after {after:?}; {} s of virtual time",
                    e.firmware, opt.pose, opt.duration
                ),
                Arm::Ethercat { iface, .. } => {
                    writeln!(out, "semdyn gravcomp: the arm on {iface} is in OP after {after:?}")
                }
            },
            Event::Commutating => writeln!(out, "semdyn gravcomp: commutating"),
            _ => Ok(()),
        };
        if said.is_ok() {
            said = line;
        }
    })
    .map_err(|e| super::identity::session_error("gravity compensation", e))?;
    said?;
    // The report.
    let invocation: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let context = format!(
        "Run: `semdyn {}`.\n\nController model: `{}` ({:?} angles); torque limits: {:?}.",
        invocation.join(" "),
        opt.model.display(),
        opt.model_angles,
        opt.torque_limits
    );
    if let Some(path) = &opt.log {
        let csv = log_csv(&outcome.report.log, &context).map_err(|error| CliError::Table {
            path: path.clone(),
            error,
        })?;
        std::fs::write(path, csv)?;
    }
    let text = outcome.to_markdown(&title, &context);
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
    Ok(u8::from(outcome.report.fault.is_some()))
}

/// The controller's model, verified as `semdyn check` verifies (the table printed):
/// a whole youBot description (gripper fingers included) is cut to the arm's chain
/// first. `None` when it is unreadable or not verified (the reason printed, for
/// `semdyn <command>`).
pub(super) fn verified_controller(
    path: &Path,
    command: &str,
    out: &mut dyn Write,
) -> Result<Option<Verified<Model>>, CliError> {
    let refuse = |out: &mut dyn Write, why: &str| {
        writeln!(
            out,
            "semdyn {command}: refusing to start: {} is {why} (see above); the controller runs only on a verified model",
            path.display()
        )
    };
    let mut model = match semdyn::formats::read(path, None) {
        Ok(m) => m,
        Err(error) => {
            writeln!(
                out,
                "semdyn check: {} is unreadable: {error}",
                path.display()
            )?;
            refuse(out, "unreadable")?;
            return Ok(None);
        }
    };
    if model.dof() > JOINT_COUNT && model.link_id(ARM_TIP).is_some() {
        model = model
            .chain_to(ARM_TIP)
            .map_err(|e| CliError::device(format!("the arm chain of {}", path.display()), e))?;
        writeln!(
            out,
            "semdyn {command}: controlling the chain to {ARM_TIP} ({} joints)",
            model.dof()
        )?;
    }
    let states = 2000;
    let options = super::check::verify_options(&model, states, 1);
    match verify(model, &options, super::check::progress(states)) {
        Ok(verified) => {
            super::check::table(&verified, verified.report(), out)?;
            Ok(Some(verified))
        }
        Err(refused) => {
            super::check::table(&refused.model, &refused.report, out)?;
            refuse(out, "not verified")?;
            Ok(None)
        }
    }
}

pub(super) fn read(p: &Path) -> Result<Model, CliError> {
    semdyn::formats::read(p, None).map_err(|error| CliError::Model {
        path: p.to_path_buf(),
        error,
    })
}
