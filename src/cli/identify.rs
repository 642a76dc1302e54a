//! `semdyn identify`: a recorded run and a prior model into an
//! [`Identification`](semdyn::identify::identification::Identification); the
//! identified model written in the prior's format, linted and verified; the report
//! (Markdown with SVG plots) or JSON.

use std::io::Write;
use std::path::{Path, PathBuf};

use semdyn::formats::Format;
use semdyn::identify::estimate::{FitOptions, Method};
use semdyn::identify::identification::{Extras, Identification, Options as RunOptions};
use semdyn::identify::record::Record;
use semdyn::identify::samples::SampleOptions;
use semdyn::identify::stack::{FrictionTerms, Terms};
use semdyn::model::Model;
use semdyn::model::lint::{LintOptions, Severity, lint};
use semdyn::verify::{VerifyOptions, verify};
use semdyn::youbot::angles::{CandleOffsets, ModelAngles};
use semdyn::youbot::{ArmJoint, JOINT_COUNT};

use super::CliError;
use super::gravcomp::AnglesChoice;

/// The friction terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FrictionChoice {
    /// None.
    None,
    /// Coulomb.
    Coulomb,
    /// Coulomb and viscous.
    #[value(name = "coulomb+viscous")]
    CoulombViscous,
}

/// The estimator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodChoice {
    /// Ordinary least squares on the base parameters.
    Ols,
    /// Least squares weighted by each joint's residual noise.
    Wls,
    /// Least squares pulled toward the prior (ridge).
    Ridge,
    /// Physically consistent least squares (every body's pseudo-inertia positive definite).
    Physical,
}

/// The options of `semdyn identify`.
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The recorded run (the CSV of `semdyn track --record`, or a log with its columns)
    #[arg(long)]
    pub data: PathBuf,
    /// The prior model (its regressor, the parameters the data cannot see, the format
    /// of --out)
    #[arg(long, default_value = "models/youbot/store.urdf")]
    pub model: PathBuf,
    /// The joint-angle convention of the prior
    #[arg(long, value_enum, default_value_t = AnglesChoice::Store)]
    pub model_angles: AnglesChoice,
    /// The friction terms
    #[arg(long, value_enum, default_value_t = FrictionChoice::CoulombViscous)]
    pub friction: FrictionChoice,
    /// Leave out the armature (the rotor's reflected inertia) of every joint
    #[arg(long)]
    pub no_armature: bool,
    /// The estimator
    #[arg(long, value_enum, default_value_t = MethodChoice::Physical)]
    pub method: MethodChoice,
    /// A held-out run to score the identified model on (not fitted)
    #[arg(long)]
    pub holdout: Option<PathBuf>,
    /// Write the identified model here, in the prior's format
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print JSON instead of Markdown
    #[arg(long)]
    pub json: bool,
    /// Write the Markdown report here, with one SVG plot per joint in `<stem>-plots/`
    /// (default: print it)
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// The low-pass cut-off (Hz; default: twenty times the desired angles' band)
    #[arg(long)]
    pub cutoff: Option<f64>,
    /// Keep every N-th filtered sample
    #[arg(long, default_value_t = 10)]
    pub decimate: usize,
    /// The phase of the record to fit (default: `track`, or every row)
    #[arg(long)]
    pub phase: Option<String>,
    /// Leave out a joint's rows below this |q̇| (rad/s)
    #[arg(long, default_value_t = 0.05)]
    pub reversal_band: f64,
    /// Leave out every row this close to a reversal of any joint (s; default 1.5
    /// cut-off periods)
    #[arg(long)]
    pub reversal_window: Option<f64>,
    /// The ridge's λ (relative to the scaled columns)
    #[arg(long, default_value_t = 1e-5)]
    pub ridge: f64,
    /// The physical fit's pull toward the prior (relative to the scaled columns)
    #[arg(long, default_value_t = 1e-8)]
    pub prior_weight: f64,
    /// Warn above this condition number of the scaled base columns
    #[arg(long, default_value_t = 1000.0)]
    pub condition_limit: f64,
    /// The current reading's noise (± mA, uniform whole mA), for the noise floor
    #[arg(long, default_value_t = 3.0)]
    pub current_noise_ma: f64,
    /// The emulated arm's true model, to compare with (the plant of `semdyn track
    /// --plant`)
    #[arg(long)]
    pub truth: Option<PathBuf>,
    /// Every link of the true model this many times as dense (`semdyn track
    /// --plant-scale`)
    #[arg(long, default_value_t = 1.0)]
    pub truth_scale: f64,
    /// The true rotor inertias: the data sheet's times this (`--plant-rotor-inertia`)
    #[arg(long, default_value_t = 1.0)]
    pub truth_rotor_inertia: f64,
    /// The true friction: the emulated arm's times this (`--plant-friction`)
    #[arg(long, default_value_t = 1.0)]
    pub truth_friction: f64,
    /// Skip the diagnosis of the identified model against the prior
    #[arg(long)]
    pub no_diagnose: bool,
}

/// Prints `why` as `semdyn identify`'s usage error: exit 2.
fn usage(out: &mut dyn Write, why: std::fmt::Arguments<'_>) -> Result<u8, CliError> {
    writeln!(out, "semdyn identify: {why}")?;
    Ok(2)
}

/// Reads a record, or says why not (exit 2).
fn record(path: &Path) -> Result<Result<Record, String>, CliError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => return Ok(Err(format!("{}: {e}", path.display()))),
    };
    Ok(Record::from_csv(&text).map_err(|e| format!("{}: {e}", path.display())))
}

/// A model of the arm: the file, cut to the arm's chain when it has more joints (the
/// whole file is returned too, to write the identified chain back into).
fn arm_model(path: &Path) -> Result<(Model, Format, Option<Model>), CliError> {
    let model = super::gravcomp::read(path)?;
    let text = std::fs::read_to_string(path)?;
    let format = Format::detect(&text).unwrap_or(Format::Urdf);
    if model.dof() > JOINT_COUNT && model.link_id(super::gravcomp::ARM_TIP).is_some() {
        let chain = model
            .chain_to(super::gravcomp::ARM_TIP)
            .map_err(|e| CliError::device(format!("the arm chain of {}", path.display()), e))?;
        Ok((chain, format, Some(model)))
    } else {
        Ok((model, format, None))
    }
}

/// `whole` with the identified chain's link inertials and joint dynamics, by name:
/// what the chain does not hold (a mobile base, a gripper) keeps the prior's values.
fn into_whole(chain: &Model, whole: &Model) -> Model {
    let mut out = whole.clone();
    for link in chain.links() {
        if let Some(id) = out.link_id(&link.name) {
            out.assume_inertial(id, link.inertial().clone());
        }
    }
    for joint in chain.joints() {
        if let (Some(id), Some(d)) = (out.joint_id(&joint.name), joint.dynamics) {
            *out.joint_mut(id).dynamics = Some(d);
        }
    }
    out
}

/// Runs `semdyn identify`; exit 0 when the identified model is physical, lint-clean
/// and verified and there are no warnings, 1 otherwise, 2 for unusable input.
///
/// # Errors
/// [`CliError`] for a model that cannot be read or output that cannot be written.
pub fn run_identify(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    for (name, value) in [
        ("--reversal-band", opt.reversal_band),
        ("--ridge", opt.ridge),
        ("--prior-weight", opt.prior_weight),
        ("--condition-limit", opt.condition_limit),
        ("--current-noise-ma", opt.current_noise_ma),
        ("--truth-rotor-inertia", opt.truth_rotor_inertia),
        ("--truth-friction", opt.truth_friction),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return usage(
                out,
                format_args!("{name} {value} is not a finite number ≥ 0"),
            );
        }
    }
    if !(opt.truth_scale.is_finite() && opt.truth_scale > 0.0) {
        return usage(
            out,
            format_args!(
                "--truth-scale {} is not a finite number > 0",
                opt.truth_scale
            ),
        );
    }
    if let Some(w) = opt.reversal_window
        && !(w.is_finite() && w >= 0.0)
    {
        return usage(
            out,
            format_args!("--reversal-window {w} is not a finite number ≥ 0"),
        );
    }
    if opt.decimate == 0 {
        return usage(out, format_args!("--decimate must be at least 1"));
    }
    let data = match record(&opt.data)? {
        Ok(r) => r,
        Err(why) => return usage(out, format_args!("{why}")),
    };
    let holdout = match &opt.holdout {
        Some(p) => match record(p)? {
            Ok(r) => Some(r),
            Err(why) => return usage(out, format_args!("{why}")),
        },
        None => None,
    };
    let (prior, format, whole) = arm_model(&opt.model)?;
    let truth = match &opt.truth {
        Some(p) => {
            let (m, _, _) = arm_model(p)?;
            let m = m
                .with_inertia_scaled(opt.truth_scale)
                .map_err(|e| CliError::device(format!("--truth-scale on {}", p.display()), e))?;
            let friction = ArmJoint::ALL.map(semdyn::sim::plant::Friction::arm);
            let rotor = semdyn::sim::plant::rotor_inertia();
            let extras = Extras {
                coulomb: friction
                    .iter()
                    .map(|f| f.coulomb * opt.truth_friction)
                    .collect(),
                viscous: friction
                    .iter()
                    .map(|f| f.viscous * opt.truth_friction)
                    .collect(),
                armature: rotor.iter().map(|r| r * opt.truth_rotor_inertia).collect(),
            };
            Some((m, extras))
        }
        None => None,
    };
    let options = RunOptions {
        samples: SampleOptions {
            cutoff: opt.cutoff,
            decimate: opt.decimate,
            phase: opt.phase.clone(),
            reversal_band: opt.reversal_band,
            reversal_window: opt.reversal_window,
            angles: match opt.model_angles {
                AnglesChoice::Store => ModelAngles::Store,
                AnglesChoice::Raw => ModelAngles::Raw,
            },
            offsets: CandleOffsets::quick_reference(),
        },
        terms: Terms {
            friction: match opt.friction {
                FrictionChoice::None => FrictionTerms::None,
                FrictionChoice::Coulomb => FrictionTerms::Coulomb,
                FrictionChoice::CoulombViscous => FrictionTerms::CoulombViscous,
            },
            armature: !opt.no_armature,
        },
        fit: FitOptions {
            method: match opt.method {
                MethodChoice::Ols => Method::Ols,
                MethodChoice::Wls => Method::Wls,
                MethodChoice::Ridge => Method::Ridge,
                MethodChoice::Physical => Method::Physical,
            },
            ridge: opt.ridge,
            prior_weight: opt.prior_weight,
            ..FitOptions::default()
        },
        condition_limit: opt.condition_limit,
        current_noise_ma: opt.current_noise_ma,
        diagnose: !opt.no_diagnose,
    };
    let id = match Identification::run(
        &prior,
        &data,
        holdout.as_ref(),
        truth.as_ref().map(|(m, e)| (m, e)),
        &options,
    ) {
        Ok(id) => id,
        Err(e) => return usage(out, format_args!("{e}")),
    };
    // The identified model (in the whole prior when the chain was cut from it): lint
    // and verifier, as `semdyn check` runs them.
    let written = whole.as_ref().map(|w| into_whole(&id.updated.model, w));
    let model = written.as_ref().unwrap_or(&id.updated.model);
    let findings = lint(model, &LintOptions::default());
    let lint_errors = findings.count(Severity::Error);
    let lint_warnings = findings.count(Severity::Warning);
    let verified = verify(model.clone(), &VerifyOptions::default(), |_| {}).is_ok();
    if let Some(path) = &opt.out {
        let text = semdyn::formats::write(model, format).map_err(CliError::Convert)?;
        std::fs::write(path, text)?;
    }
    let ok = id.warnings.is_empty() && lint_errors == 0 && verified;
    if opt.json {
        let mut json = id.json();
        json["model"] = serde_json::json!({
            "out": opt.out.as_ref().map(|p| p.display().to_string()),
            "format": format.name(),
            "lint_errors": lint_errors,
            "lint_warnings": lint_warnings,
            "verified": verified,
        });
        writeln!(out, "{json:#}")?;
    } else {
        let check = format!(
            "The identified model{}: lint {lint_errors} errors, {lint_warnings} warnings; the engines' cross-check (`semdyn check`) {}.\n\nArmature per joint (kg·m², not in the model file): {}.\n",
            opt.out.as_ref().map_or(String::new(), |p| format!(
                " ({}, {})",
                p.display(),
                format.name()
            )),
            if verified { "passes" } else { "**fails**" },
            id.updated
                .armature
                .iter()
                .map(|a| format!("{a:.5}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        match &opt.report {
            Some(path) => {
                let stem = path.file_stem().map_or_else(
                    || "identify".to_string(),
                    |s| s.to_string_lossy().into_owned(),
                );
                let dir = path.parent().unwrap_or(Path::new("."));
                let plot_dir = dir.join(format!("{stem}-plots"));
                std::fs::create_dir_all(&plot_dir)?;
                let mut names = Vec::new();
                for (name, svg) in id.plots() {
                    std::fs::write(plot_dir.join(format!("{name}.svg")), svg)?;
                    names.push(format!("{stem}-plots/{name}.svg"));
                }
                let text = id.markdown("Identification", Some(&names));
                std::fs::write(path, format!("{text}\n## The identified model\n\n{check}"))?;
                for w in &id.warnings {
                    writeln!(out, "semdyn identify: warning: {w}")?;
                }
                writeln!(out, "semdyn identify: {check}")?;
                writeln!(out, "semdyn identify: report written to {}", path.display())?;
            }
            None => {
                writeln!(out, "{}", id.markdown("Identification", None))?;
                writeln!(out, "## The identified model\n\n{check}")?;
            }
        }
    }
    Ok(if ok { 0 } else { 1 })
}
