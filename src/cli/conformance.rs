//! `semdyn conformance`: semdyn's engines against the golden vectors of Pinocchio,
//! KDL and MuJoCo, and the Markdown report of it.

use std::io::Write;
use std::path::PathBuf;

use semdyn::report::conformance::{check_all, markdown};

use super::CliError;

pub struct Options {
    pub golden: PathBuf,
    pub root: PathBuf,
    pub report: Option<PathBuf>,
}

pub fn run(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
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
