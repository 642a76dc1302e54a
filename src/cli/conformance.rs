//! `semdyn conformance`: semdyn's engines against the golden vectors of Pinocchio,
//! KDL and MuJoCo, and the Markdown report of it; with `--engine-cmd`, an external
//! program refereed the same way (`semdyn::testing`).

use std::io::Write;
use std::path::PathBuf;

use semdyn::report::conformance::{check_all, markdown};

use super::CliError;

/// `semdyn conformance`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct Args {
    /// The directory of golden files.
    #[arg(long, default_value = "conformance/golden")]
    pub golden: PathBuf,
    /// The directory the golden files' model paths are relative to.
    #[arg(long, default_value = ".")]
    pub root: PathBuf,
    /// Write the Markdown report here (`reports/conformance.md`).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Referee an external program instead: `CMD` (run through `sh -c`) speaks
    /// the line protocol of `docs/testing.md` on stdin/stdout; its numbers are
    /// compared with semdyn's (and the libraries' for a shipped case) and a
    /// difference is diagnosed. Exit 0 when it conforms, 1 when it differs.
    #[arg(long, value_name = "CMD")]
    pub engine_cmd: Option<String>,
    /// With --engine-cmd: the model to referee on (any format).
    #[arg(long, conflicts_with = "case")]
    pub model: Option<PathBuf>,
    /// With --engine-cmd: the shipped case to referee on, over its golden states
    /// (a name that is not a case lists the cases).
    #[arg(long)]
    pub case: Option<String>,
    /// With --engine-cmd --model: how many seeded states (half at rest).
    #[arg(long, default_value_t = 24)]
    pub states: usize,
    /// With --engine-cmd --model: their seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// With --engine-cmd: an absolute tolerance instead of 1e-6 of each
    /// quantity's scale.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// With --engine-cmd: the links whose poses and Jacobians are asked for
    /// (repeatable; default every link but the root).
    #[arg(long = "link")]
    pub links: Vec<String>,
    /// With --engine-cmd: seconds to wait for one line of the program.
    #[arg(long, default_value_t = 60, value_parser = clap::value_parser!(u64).range(1..))]
    pub timeout: u64,
    /// With --engine-cmd: print the report as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn main(a: Args, out: &mut dyn Write) -> Result<u8, CliError> {
    match a.engine_cmd.clone() {
        None => run(&a, out),
        Some(command) => referee(&command, &a, out),
    }
}

pub fn run(opt: &Args, out: &mut dyn Write) -> Result<u8, CliError> {
    let reports = check_all(&opt.golden, &opt.root).map_err(CliError::Conformance)?;
    let all = reports.iter().all(|r| r.agrees());
    for r in &reports {
        let worst = r
            .rows
            .iter()
            .filter(|x| x.subject.starts_with("semdyn"))
            .fold(0.0f64, |w, x| w.max(x.max_rel));
        let oracles: Vec<&str> = r.versions.keys().map(String::as_str).collect();
        writeln!(
            out,
            "{:<36} {:>3} states  worst {:>8.1e} relative  {:<28} {}",
            r.case,
            r.states,
            worst,
            oracles.join(", "),
            if r.agrees() { "agrees" } else { "DIFFERS" }
        )?;
        for f in &r.failures {
            writeln!(out, "    {f}")?;
        }
    }
    writeln!(
        out,
        "\nverdict: {} ({} cases)",
        if all {
            "every engine agrees with every library, every difference predicted"
        } else {
            "not in agreement"
        },
        reports.len()
    )?;
    if let Some(path) = &opt.report {
        std::fs::write(path, markdown(&reports)).map_err(CliError::Io)?;
        writeln!(out, "report written to {}", path.display())?;
    }
    Ok(if all { 0 } else { 1 })
}

pub fn referee(command: &str, opt: &Args, out: &mut dyn Write) -> Result<u8, CliError> {
    use semdyn::testing::{self, external::External};
    let (mut referee, urdf, path) = match (&opt.model, &opt.case) {
        (Some(path), _) => {
            let model = semdyn::formats::read(path, None).map_err(|error| CliError::Model {
                path: path.clone(),
                error,
            })?;
            let urdf = semdyn::formats::urdf::write(&model);
            (
                testing::Referee::new(model)
                    .states(opt.states)
                    .seed(opt.seed),
                urdf,
                std::fs::canonicalize(path).ok(),
            )
        }
        (None, Some(name)) => {
            let referee = testing::Referee::case(name).map_err(CliError::Referee)?;
            let case = testing::corpus::case(name).ok_or(CliError::NoModel)?;
            let path = std::fs::canonicalize(case.model_path).ok();
            (referee, case.model_text.to_string(), path)
        }
        (None, None) => return Err(CliError::NoModel),
    };
    if let Some(t) = opt.tolerance {
        referee = referee.tolerance(t);
    }
    if !opt.links.is_empty() {
        referee = referee.links(opt.links.iter().cloned());
    }
    let links = referee.asked_links().map_err(CliError::Referee)?;
    let mut engine = External::spawn(
        command,
        referee.model(),
        &urdf,
        path.as_deref(),
        &links,
        std::time::Duration::from_secs(opt.timeout),
    )
    .map_err(CliError::External)?;
    let report = referee.check(&mut engine);
    // A program that hung, exited or broke the protocol is an error, not a report.
    if let Some(e) = engine.take_error() {
        return Err(CliError::External(e));
    }
    let report = report.map_err(CliError::Referee)?;
    if opt.json {
        writeln!(out, "{:#}", report.json())?;
    } else {
        writeln!(out, "{report}")?;
    }
    Ok(if report.passed() { 0 } else { 1 })
}
