//! The subcommands. This is the only layer that prints.

mod check;
mod conformance;
mod convert;
mod diagnose;
mod emulate;
mod eval;
mod gravcomp;
mod identify;
mod identity;
mod lint;
mod probe;
mod rules;
mod track;
mod zoo;

use std::fmt;
use std::io::{self, Write};
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// semdyn: rigid-body geometry and dynamics that cannot be silently wrong.
#[derive(Debug, Parser)]
#[command(name = "semdyn", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the semantic rule table (or one rule in full, with its checks and fixes).
    Rules {
        /// A rule ID (e.g. T2); omit for the whole table.
        id: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TableFormat::Text)]
        format: TableFormat,
    },
    /// Lint a robot model: topology, kinematics, inertial validity and plausibility,
    /// convention hazards, and what each consumer (KDL, Pinocchio, MuJoCo, PyBullet,
    /// urdf-rs) will use per link. Exit 0 clean, 1 warnings with --deny-warnings,
    /// 2 errors or unreadable input.
    Lint {
        /// The model file (URDF, or TOML with a `format` key).
        model: PathBuf,
        /// Read the file in this format instead of detecting it.
        #[arg(long, value_enum)]
        format: Option<ModelFormat>,
        /// Print JSON instead of tables.
        #[arg(long)]
        json: bool,
        /// Exit 1 when there are warnings.
        #[arg(long)]
        deny_warnings: bool,
        /// A model of the same robot to compare CoMs and masses with, both at q = 0
        /// (links paired by name). A youBot arm is compared with the shipped store
        /// model automatically.
        #[arg(long)]
        reference: Option<PathBuf>,
    },
    /// Verify a model: parse, lint, then every engine on seeded random states (τ, g,
    /// M, FD) and the identities. Exit 0 verified, 1 not verified, 2 unreadable.
    Check {
        /// The model file.
        model: PathBuf,
        /// Read the file in this format instead of detecting it.
        #[arg(long, value_enum)]
        format: Option<ModelFormat>,
        /// Print JSON instead of the table.
        #[arg(long)]
        json: bool,
        /// How many random states.
        #[arg(long, default_value_t = 2000)]
        states: usize,
        /// The seed of the state generator.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Test-only: run the KDL-style engine with a known defect, to show that the
        /// check catches it (`drop-change-point`).
        #[arg(long, hide = true, value_enum)]
        inject_fault: Option<InjectedFault>,
    },
    /// Evaluate τ, g, C·q̇, M or FD for states given in a CSV or JSON file (see
    /// `semdyn eval --help` and the docs of the format: columns `q.<joint>`,
    /// `qd.<joint>`, `qdd.<joint>`, `tau.<joint>` in SI units).
    Eval {
        /// The model file.
        model: PathBuf,
        /// The states file (CSV with a header, or JSON).
        #[arg(long)]
        states: PathBuf,
        /// The engine.
        #[arg(long, value_enum, default_value_t = eval::EngineChoice::Typed)]
        engine: eval::EngineChoice,
        /// The quantity.
        #[arg(long, value_enum, default_value_t = eval::Quantity::Tau)]
        quantity: eval::Quantity,
        /// Read the model in this format instead of detecting it.
        #[arg(long, value_enum)]
        format: Option<ModelFormat>,
        /// Print JSON instead of CSV.
        #[arg(long)]
        json: bool,
        /// The link whose Jacobian `--quantity j-world|j-body` evaluates.
        #[arg(long)]
        link: Option<String>,
    },
    /// Check every engine against the golden vectors of Pinocchio, Orocos KDL and
    /// MuJoCo (`conformance/golden/`), with each library's conventions applied, and
    /// optionally write the Markdown report. Exit 0 in agreement, 1 not, 2 unreadable.
    /// With --engine-cmd, referee another program instead over a line protocol
    /// (docs/testing.md): exit 0 when it conforms, 1 when it differs, 2 when it cannot
    /// be refereed.
    Conformance(conformance::Args),
    /// Serve the emulated youBot arm (joint firmware models over the store model's
    /// dynamics) as an EtherCAT segment on a network interface (e.g. one end of a
    /// veth pair) for a master on the other end. Needs CAP_NET_RAW.
    Emulate(emulate::Options),
    /// Verified gravity compensation: check the controller's model (refusing an
    /// unverified one), bring the arm up, hold it with g(q) through the safety layer
    /// every 1 ms, and write a report (drift, torques, cycle times, faults). Exit 0
    /// when the run ended without a fault, 1 with one or on an unverified model, 2
    /// for unreadable input.
    Gravcomp(gravcomp::Options),
    /// A first contact with an arm: bring the bus no further than SAFE-OP (no output
    /// is applied, nothing can move), print every device's name, vendor, product,
    /// revision, serial and state, each joint's process-data layout and firmware
    /// version, take the bus back to INIT, and say whether it is the arm expected.
    /// `--write-identity FILE` pins what was found for `--identity FILE`. Exit 0 when
    /// it is the arm expected, 1 when not, 2 when it cannot be probed.
    Probe(probe::Options),
    /// A tracking check: verify the controller's model (refusing an unverified one),
    /// bring the arm up, move it slowly to the trajectory's start, track a sine, a
    /// Fourier excitation or steps on the chosen joints through the safety layer every
    /// 1 ms, return to where it started, and write the report (errors, torque split,
    /// faults, cycle times, plots). Exit 0 when every tracked joint stayed within
    /// --tolerance and nothing tripped, 1 otherwise, 2 for unusable options.
    Track(track::Options),
    /// Inertial-parameter identification from a recorded run (`semdyn track
    /// --record`): the base parameters (by QR with column pivoting, printed in words),
    /// friction and armature, by ordinary, weighted, ridge or physically consistent
    /// least squares; the condition number of the excitation; the torque prediction on
    /// a held-out run against the prior; the identified model written in the prior's
    /// format, linted, verified and diagnosed against the prior. Exit 0 when the
    /// identified model is physical, lint-clean and verified and nothing was warned
    /// about, 1 otherwise, 2 for unusable input.
    Identify(identify::Options),
    /// `semdyn check` on every URDF under a directory (a public model collection):
    /// one line per file with its outcome, any panic caught and reported; with
    /// `--expect`, exit 1 when an outcome is not the expected one; with `--report`,
    /// the Markdown table. Exit 0 when no file panicked and every outcome was
    /// expected.
    Zoo(zoo::Options),
    /// Name the convention mistake behind a torque difference: MODEL against another
    /// model of the same robot or a table of another side's τ, g or M (another
    /// library, a MATLAB script, a log of the arm). The verdict is `agree`,
    /// `explained` (catalogued mistakes, on which link or joint, with fitted
    /// parameters, account for it) or `unexplained` (the best partial explanations).
    /// Exit 0 agree, 1 explained or unexplained, 2 unreadable input.
    Diagnose(diagnose::Options),
    /// Convert a model between formats (through the canonical model).
    Convert {
        /// The model file.
        model: PathBuf,
        /// The target format.
        #[arg(long, value_enum)]
        to: ModelFormat,
        /// Read the file in this format instead of detecting it.
        #[arg(long, value_enum)]
        format: Option<ModelFormat>,
        /// Write here instead of standard output.
        #[arg(long, short)]
        output: Option<PathBuf>,
        /// Replace every physically invalid inertial (lint errors L15, L17, L18) by
        /// the nearest valid one (mass and CoM kept, the tensor about the CoM
        /// projected in the Frobenius norm), and report on stderr what changed and
        /// the torque change on seeded random states.
        #[arg(long)]
        repair: bool,
        /// How many random states the torque report of --repair uses.
        #[arg(long, default_value_t = 1000, requires = "repair")]
        states: usize,
        /// The seed of those states.
        #[arg(long, default_value_t = 1, requires = "repair")]
        seed: u64,
    },
}

/// Robot model file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelFormat {
    /// URDF.
    Urdf,
    /// KDL chain (TOML).
    Kdl,
    /// Featherstone model (TOML).
    Featherstone,
    /// youBot-store parameter table (TOML).
    YoubotStore,
    /// DH table (TOML).
    Dh,
}

impl From<ModelFormat> for semdyn::formats::Format {
    fn from(f: ModelFormat) -> Self {
        use semdyn::formats::Format as F;
        match f {
            ModelFormat::Urdf => F::Urdf,
            ModelFormat::Kdl => F::Kdl,
            ModelFormat::Featherstone => F::Featherstone,
            ModelFormat::YoubotStore => F::YoubotStore,
            ModelFormat::Dh => F::Dh,
        }
    }
}

/// Output format of the tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    /// Aligned plain text.
    Text,
    /// A Markdown table.
    Markdown,
}

/// A known defect to put into the KDL-style engine (`semdyn check --inject-fault`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum InjectedFault {
    /// The RNE forward sweep drops the change of reference point.
    DropChangePoint,
}

impl From<InjectedFault> for semdyn::conventions::kdl::Mutation {
    fn from(f: InjectedFault) -> Self {
        match f {
            InjectedFault::DropChangePoint => semdyn::conventions::kdl::Mutation::DropChangePoint,
        }
    }
}

/// A failure the CLI reports.
#[derive(Debug)]
pub enum CliError {
    /// No rule has this ID.
    UnknownRule(String),
    /// Writing the output failed.
    Io(io::Error),
    /// A model file could not be read.
    Model {
        /// The file.
        path: PathBuf,
        /// Why.
        error: semdyn::formats::FormatError,
    },
    /// A table of states could not be read.
    Table {
        /// The file.
        path: PathBuf,
        /// Why.
        error: semdyn::formats::table::TableError,
    },
    /// `--table-angles raw` with a model that is not a youBot arm.
    NotYoubot {
        /// The model.
        model: String,
    },
    /// A youBot angle or torque that is not finite.
    Angle(semdyn::youbot::AngleError),
    /// A diagnosis could not be made.
    Diagnose {
        /// The reference.
        path: PathBuf,
        /// Why.
        error: semdyn::diagnose::DiagnoseError,
    },
    /// A model could not be written in the requested format.
    Convert(semdyn::formats::FormatError),
    /// A model has an invalid inertial with no nearest valid one.
    Repair {
        /// The file.
        path: PathBuf,
        /// Which links, and why.
        error: semdyn::model::RepairError,
    },
    /// An engine refused a state.
    Dynamics(semdyn::dynamics::StateError),
    /// A golden file or its model could not be read.
    Conformance(semdyn::report::conformance::ConformanceError),
    /// The referee could not referee (`conformance --engine-cmd`).
    Referee(semdyn::testing::RefereeError),
    /// The external engine could not be run or broke the protocol.
    External(semdyn::testing::external::ExternalError),
    /// `conformance --engine-cmd` without `--model` or `--case`.
    NoModel,
    /// A file of expected outcomes could not be read.
    Expected {
        /// The file.
        path: PathBuf,
        /// Why.
        error: zoo::ExpectedError,
    },
    /// A network interface, the arm or the emulated segment could not be used.
    Device {
        /// What could not be used ("the emulated arm", an interface).
        what: String,
        /// Why.
        source: Box<dyn std::error::Error + Send + Sync>,
        /// What usually fixes it.
        hint: Option<&'static str>,
    },
}

impl CliError {
    /// A [`CliError::Device`]: `what` could not be used, because of `source`.
    pub fn device(
        what: impl Into<String>,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> CliError {
        CliError::Device {
            what: what.into(),
            source: Box::new(source),
            hint: None,
        }
    }

    /// The same error with what usually fixes it.
    pub fn with_hint(self, hint: &'static str) -> CliError {
        match self {
            CliError::Device { what, source, .. } => CliError::Device {
                what,
                source,
                hint: Some(hint),
            },
            other => other,
        }
    }
}

impl CliError {
    /// The process exit code: 2 for unreadable input, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Model { .. }
            | CliError::Table { .. }
            | CliError::Diagnose { .. }
            | CliError::NotYoubot { .. }
            | CliError::Angle(_)
            | CliError::Conformance(_)
            | CliError::Referee(_)
            | CliError::External(_)
            | CliError::NoModel
            | CliError::Expected { .. } => 2,
            _ => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::UnknownRule(id) => write!(
                f,
                "no rule {id:?}; `semdyn rules` lists them (IDs such as P2, T2, I1)"
            ),
            CliError::Io(err) => write!(f, "cannot write the output: {err}"),
            CliError::Model { path, error } => write!(f, "{}: {error}", path.display()),
            CliError::Table { path, error } => write!(f, "{}: {error}", path.display()),
            CliError::Diagnose { path, error } => write!(f, "{}: {error}", path.display()),
            CliError::NotYoubot { model } => write!(
                f,
                "--table-angles raw: `{model}` is not a youBot arm (links arm_link_0…5, joints arm_joint_1…5)"
            ),
            CliError::Angle(error) => write!(f, "{error}"),
            CliError::Convert(error) => write!(f, "{error}"),
            CliError::Repair { path, error } => write!(f, "{}: {error}", path.display()),
            CliError::Dynamics(error) => write!(f, "{error}"),
            CliError::Conformance(error) => write!(f, "{error}"),
            CliError::Referee(error) => write!(f, "{error}"),
            CliError::External(error) => write!(f, "{error}"),
            CliError::NoModel => write!(
                f,
                "--engine-cmd needs --model FILE or --case NAME (the cases: {})",
                semdyn::testing::corpus::CASES
                    .iter()
                    .map(|c| c.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            CliError::Expected { path, error } => write!(f, "{}: {error}", path.display()),
            CliError::Device { what, source, hint } => {
                write!(f, "{what}: {source}")?;
                match hint {
                    Some(hint) => write!(f, " ({hint})"),
                    None => Ok(()),
                }
            }
        }
    }
}

impl From<io::Error> for CliError {
    fn from(err: io::Error) -> Self {
        CliError::Io(err)
    }
}

/// Runs one command, writing its output to `out`; returns the exit code.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<u8, CliError> {
    match cli.command {
        Command::Rules { id, format } => rules::run(id.as_deref(), format, out).map(|()| 0),
        Command::Lint {
            model,
            format,
            json,
            deny_warnings,
            reference,
        } => lint::run(
            &lint::Options {
                path: model,
                format: format.map(Into::into),
                json,
                deny_warnings,
                reference,
            },
            out,
        ),
        Command::Check {
            model,
            format,
            json,
            states,
            seed,
            inject_fault,
        } => check::run(
            &check::Options {
                path: model,
                format: format.map(Into::into),
                json,
                states,
                seed,
                inject_fault: inject_fault.map(Into::into),
            },
            out,
        ),
        Command::Eval {
            model,
            states,
            engine,
            quantity,
            format,
            json,
            link,
        } => eval::run(
            &eval::Options {
                path: model,
                format: format.map(Into::into),
                states,
                engine,
                quantity,
                json,
                link,
            },
            out,
        ),
        Command::Conformance(args) => conformance::main(args, out),
        Command::Emulate(options) => emulate::run(&options, out),
        Command::Zoo(options) => zoo::run(&options, out),
        Command::Diagnose(options) => diagnose::run(&options, out, &mut io::stderr().lock()),
        Command::Gravcomp(options) => gravcomp::run_gravcomp(&options, out),
        Command::Track(options) => track::run_track(&options, out),
        Command::Probe(options) => probe::run(&options, out),
        Command::Identify(options) => identify::run_identify(&options, out),
        Command::Convert {
            model,
            to,
            format,
            output,
            repair,
            states,
            seed,
        } => convert::run(
            &convert::Options {
                path: model,
                from: format.map(Into::into),
                to: to.into(),
                output,
                repair,
                states,
                seed,
            },
            out,
            &mut io::stderr().lock(),
        )
        .map(|()| 0),
    }
}

/// Prints a JSON value, pretty, on its own lines.
fn print_json(out: &mut dyn Write, value: &serde_json::Value) -> Result<(), CliError> {
    // A `Value` always serialises.
    writeln!(
        out,
        "{}",
        serde_json::to_string_pretty(value).unwrap_or_default()
    )?;
    Ok(())
}

/// Reads a model file, naming the file in the error.
fn load(
    path: &std::path::Path,
    format: Option<semdyn::formats::Format>,
) -> Result<semdyn::model::Model, CliError> {
    semdyn::formats::read(path, format).map_err(|error| CliError::Model {
        path: path.to_path_buf(),
        error,
    })
}
