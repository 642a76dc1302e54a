//! `semdyn track`: the options into a [`Plan`] for [`semdyn::session::track::run`],
//! then the report (Markdown with SVG plots), the JSON summary and the per-cycle CSV.
//! The controller's model is verified first, as `semdyn gravcomp` does.

use std::io::Write;
use std::path::PathBuf;
use std::time::Duration;

use semdyn::control::friction::{Compensation, FrictionCompensation};
use semdyn::control::gravcomp::ModelAngles;
use semdyn::control::safety::TorqueLimitSet;
use semdyn::control::tracking::{Gains, Scheme, TrackerConfig};
use semdyn::control::velocity::Estimator;
use semdyn::session::arm::{Arm, EmulatedArm, Event, PlantOptions};
use semdyn::session::track::{Plan, TrajectoryKind, run};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::{ArmJoint, RawAngles};

use super::CliError;
use super::gravcomp::{
    AnglesChoice, BusChoice, INTERRUPTED, LimitChoice, catch_ctrl_c, read, verified_controller,
};

/// The trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TrajectoryChoice {
    /// The thesis's sine within the joint limits.
    Sine,
    /// The optimised finite Fourier series (excitation for identification).
    Fourier,
    /// A step of `--step` rad (tuning).
    Step,
}

/// The control law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerChoice {
    /// Cascade PI plus gravity.
    Cascade,
    /// The cascade's output as q̈ into inverse dynamics.
    Basic,
    /// The cascade's torque plus C·q̇ + g (the thesis's).
    Alternate,
    /// Computed-torque PD with the desired acceleration fed forward.
    ComputedTorque,
}

/// The friction compensation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FrictionChoice {
    /// None.
    Off,
    /// The breakaway torque while stuck, Coulomb once moving (the thesis's algorithm 2).
    Static,
    /// Coulomb alone.
    Coulomb,
}

/// The velocity estimator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum EstimatorChoice {
    /// The mean of the last `--estimator-window` differences (the thesis's, 10).
    MovingAverage,
    /// A first-order low-pass of the differences at `--estimator-hz`.
    LowPass,
    /// An alpha–beta observer on the angles (α 0.5, β 0.2).
    AlphaBeta,
}

/// The controller's armature (rotor inertia in its M).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ArmatureChoice {
    /// None (the store model has none).
    None,
    /// The data sheet's rotor inertias through the gear ratios.
    Datasheet,
}

/// The options of `semdyn track`.
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The tracked joints: a list such as `4,5`, or `all`.
    #[arg(long, default_value = "4,5")]
    pub joints: String,
    /// The trajectory.
    #[arg(long, value_enum, default_value_t = TrajectoryChoice::Sine)]
    pub trajectory: TrajectoryChoice,
    /// The control law.
    #[arg(long, value_enum, default_value_t = ControllerChoice::Alternate)]
    pub controller: ControllerChoice,
    /// The friction compensation.
    #[arg(long, value_enum, default_value_t = FrictionChoice::Off)]
    pub friction_comp: FrictionChoice,
    /// Add the viscous term to the friction compensation.
    #[arg(long)]
    pub friction_viscous: bool,
    /// The gains (TOML: `integration` and five `[[joint]]` tables; default the
    /// thesis's table 4.1 for J4 and J5).
    #[arg(long)]
    pub gains: Option<PathBuf>,
    /// The velocity estimator.
    #[arg(long, value_enum, default_value_t = EstimatorChoice::LowPass)]
    pub estimator: EstimatorChoice,
    /// The moving average's window.
    #[arg(long, default_value_t = 10)]
    pub estimator_window: usize,
    /// The low-pass's cut-off (Hz).
    #[arg(long, default_value_t = 50.0)]
    pub estimator_hz: f64,
    /// The controller's armature.
    #[arg(long, value_enum, default_value_t = ArmatureChoice::None)]
    pub armature: ArmatureChoice,
    /// The track phase's length (s).
    #[arg(long, default_value_t = 20.0)]
    pub duration: f64,
    /// The largest |error| a tracked joint may show (rad).
    #[arg(long, default_value_t = 0.05)]
    pub tolerance: f64,
    /// The sine's period T_f (s).
    #[arg(long, default_value_t = 10.0)]
    pub period: f64,
    /// The sine's margin inside the joint limits (rad).
    #[arg(long, default_value_t = 0.5)]
    pub margin: f64,
    /// The sine's largest rate (rad/s).
    #[arg(long, default_value_t = 1.2)]
    pub velocity: f64,
    /// The step's size (rad).
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub step: f64,
    /// The approach's and the return's largest rate (rad/s).
    #[arg(long, default_value_t = 0.3)]
    pub approach_velocity: f64,
    /// The controller's model.
    #[arg(long, default_value = "models/youbot/store.urdf")]
    pub model: PathBuf,
    /// The joint-angle convention of the controller's model.
    #[arg(long, value_enum, default_value_t = AnglesChoice::Store)]
    pub model_angles: AnglesChoice,
    /// The emulated arm's "true" model (default: the store model).
    #[arg(long)]
    pub plant: Option<PathBuf>,
    /// Every link of the emulated arm's model this many times as dense.
    #[arg(long, default_value_t = 1.0)]
    pub plant_scale: f64,
    /// The emulated rotor inertias: the data sheet's times this (0: none).
    #[arg(long, default_value_t = PlantOptions::realistic().rotor_inertia)]
    pub plant_rotor_inertia: f64,
    /// The emulated friction times this.
    #[arg(long, default_value_t = PlantOptions::realistic().friction)]
    pub plant_friction: f64,
    /// The emulated current loop's time constant (ms; 0: ideal).
    #[arg(long, default_value_t = 1e3 * PlantOptions::realistic().current_time_constant.as_secs_f64())]
    pub plant_current_lag_ms: f64,
    /// The emulated backlash on every joint (rad).
    #[arg(long, default_value_t = PlantOptions::realistic().backlash)]
    pub plant_backlash: f64,
    /// The emulated encoder's counts per motor revolution (4000: every tick).
    #[arg(long, default_value_t = PlantOptions::realistic().encoder_counts)]
    pub plant_encoder_counts: u32,
    /// The emulated encoder reading's noise (± ticks).
    #[arg(long, default_value_t = PlantOptions::realistic().encoder_noise_ticks)]
    pub plant_encoder_noise: i32,
    /// The emulated current reading's noise (± mA).
    #[arg(long, default_value_t = PlantOptions::realistic().current_noise_ma)]
    pub plant_current_noise: i32,
    /// The emulated current's quantum (mA).
    #[arg(long, default_value_t = PlantOptions::realistic().current_step_ma)]
    pub plant_current_step: i32,
    /// Process-data cycles of delay beyond the exchange's own.
    #[arg(long, default_value_t = PlantOptions::realistic().extra_latency)]
    pub plant_latency: usize,
    /// The emulated noise's seed.
    #[arg(long, default_value_t = PlantOptions::realistic().seed)]
    pub seed: u32,
    /// The emulated joints' firmware.
    #[arg(long, value_enum, default_value_t = JointFirmware::V2_00)]
    pub firmware: JointFirmware,
    /// The torque limit set of the safety layer.
    #[arg(long, value_enum, default_value_t = LimitChoice::Existing)]
    pub torque_limits: LimitChoice,
    /// The bus.
    #[arg(long, value_enum, default_value_t = BusChoice::Emulated)]
    pub bus: BusChoice,
    /// The interface for `--bus ethercat`.
    #[arg(long)]
    pub iface: Option<String>,
    /// The identity the arm on `--bus ethercat` must have.
    #[command(flatten)]
    pub identity: super::identity::IdentityArgs,
    /// With `--bus ethercat`: the longest a cycle's exchange may take before it is an
    /// overrun, in ms (1 for the real arm; more for an emulator on a loaded machine).
    #[arg(long, default_value_t = 1.0)]
    pub cycle_budget_ms: f64,
    /// Write every cycle here (CSV: t, phase, then q_d, q̇_d, q, q̇, τ, τ_model, I per joint).
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Print the JSON summary instead of the report.
    #[arg(long)]
    pub json: bool,
    /// Where to write the report (its plots go to `<stem>-plots/`).
    #[arg(long, default_value = "reports/track.md")]
    pub report: PathBuf,
}

/// Prints `why` as `semdyn track`'s usage error: exit 2.
fn usage(out: &mut dyn Write, why: std::fmt::Arguments<'_>) -> Result<u8, CliError> {
    writeln!(out, "semdyn track: {why}")?;
    Ok(2)
}

/// The joints of `--joints`.
fn joints(text: &str) -> Option<Vec<ArmJoint>> {
    if text == "all" {
        return Some(ArmJoint::ALL.to_vec());
    }
    let mut v = Vec::new();
    for part in text.split(',') {
        let k: usize = part.trim().parse().ok()?;
        let j = ArmJoint::from_index(k.checked_sub(1)?)?;
        if v.contains(&j) {
            return None;
        }
        v.push(j);
    }
    (!v.is_empty()).then_some(v)
}

/// `x` is finite and at least `lo` (strictly above it when `strict`).
fn within(x: f64, lo: f64, strict: bool) -> bool {
    x.is_finite() && if strict { x > lo } else { x >= lo }
}

/// Runs `semdyn track`.
pub fn run_track(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    let Some(joints) = joints(&opt.joints) else {
        return usage(
            out,
            format_args!(
                "--joints {:?} is not a list of distinct joints 1 to 5 (e.g. 4,5) or `all`",
                opt.joints
            ),
        );
    };
    for (name, value, strict) in [
        ("--duration", opt.duration, true),
        ("--tolerance", opt.tolerance, false),
        ("--period", opt.period, true),
        ("--margin", opt.margin, false),
        ("--velocity", opt.velocity, true),
        ("--approach-velocity", opt.approach_velocity, true),
        ("--plant-scale", opt.plant_scale, true),
        ("--plant-rotor-inertia", opt.plant_rotor_inertia, false),
        ("--plant-friction", opt.plant_friction, false),
        ("--plant-current-lag-ms", opt.plant_current_lag_ms, false),
        ("--plant-backlash", opt.plant_backlash, false),
        ("--estimator-hz", opt.estimator_hz, true),
        ("--cycle-budget-ms", opt.cycle_budget_ms, true),
    ] {
        if !within(value, 0.0, strict) {
            return usage(
                out,
                format_args!(
                    "{name} {value} is not a finite number {} 0",
                    if strict { ">" } else { "≥" }
                ),
            );
        }
    }
    if opt.duration > 86_400.0 {
        return usage(
            out,
            format_args!("--duration {} s is over a day", opt.duration),
        );
    }
    if !opt.step.is_finite() {
        return usage(out, format_args!("--step {} is not finite", opt.step));
    }
    if opt.plant_latency > semdyn::sim::joint::MAX_COMMAND_DELAY {
        return usage(
            out,
            format_args!(
                "--plant-latency {} is over the {} cycles the emulator models",
                opt.plant_latency,
                semdyn::sim::joint::MAX_COMMAND_DELAY
            ),
        );
    }
    if opt.plant_encoder_counts == 0 || opt.plant_encoder_counts > 4000 {
        return usage(
            out,
            format_args!(
                "--plant-encoder-counts {} is not between 1 and the encoder's 4000",
                opt.plant_encoder_counts
            ),
        );
    }
    for (name, v) in [
        ("--plant-encoder-noise", opt.plant_encoder_noise),
        ("--plant-current-noise", opt.plant_current_noise),
    ] {
        if v < 0 {
            return usage(out, format_args!("{name} {v} is negative"));
        }
    }
    if opt.plant_current_step < 1 {
        return usage(
            out,
            format_args!(
                "--plant-current-step {} is not ≥ 1 mA",
                opt.plant_current_step
            ),
        );
    }
    let gains = match &opt.gains {
        None => Gains::thesis(),
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::device(format!("the gains file {}", path.display()), e))?;
            match Gains::from_toml(&text) {
                Ok(g) => g,
                Err(e) => return usage(out, format_args!("{}: {e}", path.display())),
            }
        }
    };
    let scheme = match opt.controller {
        ControllerChoice::Cascade => Scheme::Cascade,
        ControllerChoice::Basic => Scheme::Basic,
        ControllerChoice::Alternate => Scheme::Alternate,
        ControllerChoice::ComputedTorque => Scheme::ComputedTorque,
    };
    let mode = match opt.friction_comp {
        FrictionChoice::Off => Compensation::Off,
        FrictionChoice::Static => Compensation::Breakaway,
        FrictionChoice::Coulomb => Compensation::Coulomb,
    };
    let offsets = CandleOffsets::quick_reference();
    let mut tracker = TrackerConfig::new(scheme, gains);
    tracker.friction = FrictionCompensation::youbot(mode, opt.friction_viscous);
    tracker.angles = match opt.model_angles {
        AnglesChoice::Store => ModelAngles::Store,
        AnglesChoice::Raw => ModelAngles::Raw,
    };
    tracker.offsets = offsets;
    if opt.armature == ArmatureChoice::Datasheet {
        tracker.armature = semdyn::sim::plant::rotor_inertia();
    }
    let mut excitation = String::new();
    let trajectory = match opt.trajectory {
        TrajectoryChoice::Sine => TrajectoryKind::Sine {
            period: opt.period,
            margin: opt.margin,
            velocity: opt.velocity,
        },
        TrajectoryChoice::Step => TrajectoryKind::Step {
            size: opt.step,
            at: 1.0,
        },
        TrajectoryChoice::Fourier => {
            let candle = RawAngles::candle(&offsets);
            match semdyn::session::track::excitation(&joints, candle.as_array()) {
                Ok(f) => {
                    excitation = format!(
                        " The Fourier excitation: cond(K) {:.1} over {} base columns after {} Nelder–Mead iterations (from {:.1}).",
                        f.condition, f.base_columns, f.iterations, f.initial_condition
                    );
                    TrajectoryKind::Fourier(f.trajectory)
                }
                Err(e) => return usage(out, format_args!("the Fourier trajectory: {e}")),
            }
        }
    };
    let arm = match opt.bus {
        BusChoice::Emulated => {
            let plant = match &opt.plant {
                Some(p) => Some(Box::new(read(p)?)),
                None => None,
            };
            Arm::Emulated(EmulatedArm {
                firmware: opt.firmware,
                pose: RawAngles::candle(&offsets),
                plant,
                plant_scale: opt.plant_scale,
                injection: None,
                realism: PlantOptions {
                    rotor_inertia: opt.plant_rotor_inertia,
                    friction: opt.plant_friction,
                    current_time_constant: Duration::from_secs_f64(
                        opt.plant_current_lag_ms / 1000.0,
                    ),
                    backlash: opt.plant_backlash,
                    encoder_counts: opt.plant_encoder_counts,
                    encoder_noise_ticks: opt.plant_encoder_noise,
                    current_noise_ma: opt.plant_current_noise,
                    current_step_ma: opt.plant_current_step,
                    extra_latency: opt.plant_latency,
                    seed: opt.seed,
                },
            })
        }
        BusChoice::Ethercat => {
            let Some(iface) = &opt.iface else {
                return usage(out, format_args!("--bus ethercat needs --iface IF"));
            };
            let identity = match opt.identity.expected() {
                Ok(i) => i,
                Err(e) => return usage(out, format_args!("{e}")),
            };
            Arm::Ethercat {
                iface: iface.clone(),
                identity,
            }
        }
    };
    // The verifier's table goes to the terminal unless JSON is asked for.
    let mut sink = std::io::sink();
    let talk: &mut dyn Write = if opt.json { &mut sink } else { out };
    let Some(controller) = verified_controller(&opt.model, "track", talk)? else {
        if opt.json {
            writeln!(
                out,
                "{}",
                serde_json::json!({"verdict": "refused", "reason": format!("{} is not verified", opt.model.display())})
            )?;
        }
        return Ok(1);
    };
    let mut plan = Plan::new(controller, tracker, arm);
    plan.joints = joints;
    plan.trajectory = trajectory;
    plan.duration = opt.duration;
    plan.tolerance = opt.tolerance;
    plan.approach_velocity = opt.approach_velocity;
    plan.cycle_budget = Duration::from_secs_f64(opt.cycle_budget_ms.min(1000.0) / 1000.0);
    plan.estimator = match opt.estimator {
        EstimatorChoice::MovingAverage => Estimator::MovingAverage {
            window: opt.estimator_window,
        },
        EstimatorChoice::LowPass => Estimator::LowPass {
            hz: opt.estimator_hz,
        },
        EstimatorChoice::AlphaBeta => Estimator::AlphaBeta {
            alpha: 0.5,
            beta: 0.2,
        },
    };
    plan.limits = match opt.torque_limits {
        LimitChoice::Existing => TorqueLimitSet::Existing,
        LimitChoice::New => TorqueLimitSet::New,
    };
    catch_ctrl_c();
    let mut said: Result<(), std::io::Error> = Ok(());
    let quiet = opt.json;
    let outcome = run(&plan, &INTERRUPTED, |event| {
        if quiet {
            return;
        }
        let line = match event {
            Event::InOp { after } => {
                writeln!(out, "semdyn track: the arm is in OP after {after:?}")
            }
            Event::Commutating => writeln!(out, "semdyn track: commutating"),
            _ => Ok(()),
        };
        if said.is_ok() {
            said = line;
        }
    });
    let outcome = outcome.map_err(|e| super::identity::session_error("the tracking check", e))?;
    said?;
    let invocation: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let context = format!(
        "Run: `semdyn {}`.\n\nController: {} on `{}` ({:?} angles), {:?} velocities; trajectory: {:?}; joints {}.{excitation}",
        invocation.join(" "),
        scheme.name(),
        opt.model.display(),
        opt.model_angles,
        plan.estimator,
        opt.trajectory,
        opt.joints,
    );
    if let Some(path) = &opt.record {
        std::fs::write(path, outcome.csv())
            .map_err(|e| CliError::device(format!("the record {}", path.display()), e))?;
    }
    let stem = opt
        .report
        .file_stem()
        .map_or("track".into(), |s| s.to_string_lossy().into_owned());
    let dir = opt
        .report
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let plot_dir = format!("{stem}-plots");
    std::fs::create_dir_all(dir.join(&plot_dir))?;
    let mut files = Vec::new();
    for (name, svg) in outcome.plots() {
        let file = format!("{plot_dir}/{name}.svg");
        std::fs::write(dir.join(&file), svg)?;
        files.push(file);
    }
    let text = outcome.to_markdown("Tracking check", &context, Some(&files));
    std::fs::write(&opt.report, &text)?;
    if opt.json {
        writeln!(out, "{}", outcome.json())?;
    } else {
        writeln!(out, "{text}")?;
        writeln!(
            out,
            "semdyn track: report written to {}",
            opt.report.display()
        )?;
    }
    Ok(u8::from(!outcome.passed()))
}
