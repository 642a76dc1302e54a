//! `semdyn check`: parse, lint, then the engines on seeded random states; the verdict
//! "verified" only when every quantity agrees to 1e-12 and every identity holds.

use std::io::Write;
use std::path::PathBuf;

use semdyn::conventions::featherstone::FeatherstoneEngine;
use semdyn::conventions::kdl::{KdlEngine, Mutation};
use semdyn::dynamics::check::{CrossCheck, StateBounds, TOLERANCE, cross_check, tag_check};
use semdyn::dynamics::{DynamicsEngine, TypedEngine};
use semdyn::formats::Format;
use semdyn::model::Model;
use semdyn::model::lint::{LintOptions, Severity, lint};

use super::CliError;

pub struct Options {
    pub path: PathBuf,
    pub format: Option<Format>,
    pub json: bool,
    pub states: usize,
    pub seed: u64,
    pub inject_fault: Option<String>,
}

/// The engines for `model`: the typed one first (the reference), then every
/// convention engine that can hold the model.
fn engines(model: &Model, fault: Option<Mutation>) -> (Vec<Box<dyn DynamicsEngine>>, Vec<String>) {
    let mut engines: Vec<Box<dyn DynamicsEngine>> = vec![Box::new(TypedEngine::new(model))];
    let mut skipped = Vec::new();
    match KdlEngine::new(model) {
        Ok(e) => engines.push(Box::new(match fault {
            Some(m) => e.with_mutation(m),
            None => e,
        })),
        Err(e) => skipped.push(format!("kdl: {e}")),
    }
    match FeatherstoneEngine::new(model) {
        Ok(e) => engines.push(Box::new(e)),
        Err(e) => skipped.push(format!("featherstone: {e}")),
    }
    (engines, skipped)
}

pub fn run(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    let model = match semdyn::formats::read(&opt.path, opt.format) {
        Ok(m) => m,
        Err(error) => {
            if opt.json {
                let v = serde_json::json!({
                    "model": opt.path.display().to_string(),
                    "verdict": "unreadable",
                    "error": error.to_string(),
                });
                super::print_json(out, &v)?;
            } else {
                writeln!(
                    out,
                    "semdyn check: {} is unreadable: {error}",
                    opt.path.display()
                )?;
            }
            return Ok(2);
        }
    };
    let fault = match opt.inject_fault.as_deref() {
        None => None,
        Some("drop-change-point") => Some(Mutation::DropChangePoint),
        Some(other) => {
            return Err(CliError::Convert(semdyn::formats::FormatError::Structure {
                element: "--inject-fault".to_string(),
                message: format!("unknown fault `{other}` (known: drop-change-point)"),
            }));
        }
    };
    // The lint as `semdyn lint` runs it (a youBot arm against the store model).
    let reference = semdyn::youbot::reference::store_reference(&model).and_then(Result::ok);
    let report = lint(&model, &LintOptions { reference });
    let lint_errors = report.count(Severity::Error);
    let tags = tag_check(&model);
    let (engines, skipped) = engines(&model, fault);
    let refs: Vec<&dyn DynamicsEngine> = engines.iter().map(|e| e.as_ref()).collect();
    let mut stderr = std::io::stderr();
    let step = (opt.states / 50).max(1);
    let result = cross_check(
        &model,
        &refs,
        opt.states,
        opt.seed,
        &StateBounds::default(),
        |k| {
            if (k + 1) % step == 0 || k + 1 == opt.states {
                let _ = write!(stderr, "\rsemdyn check: {}/{} states", k + 1, opt.states);
                if k + 1 == opt.states {
                    let _ = writeln!(stderr);
                }
            }
        },
    );
    let verified = lint_errors == 0 && tags.is_ok() && result.verified();
    if opt.json {
        let v = serde_json::json!({
            "model": model.name,
            "verdict": if verified { "verified" } else { "not verified" },
            "lint_errors": lint_errors,
            "semantic_tags": match &tags { Ok(n) => serde_json::json!({"ok": true, "frames": n}), Err(e) => serde_json::json!({"ok": false, "error": e}) },
            "lint_warnings": report.count(Severity::Warning),
            "tolerance": TOLERANCE,
            "engines_skipped": skipped,
            "check": result,
        });
        super::print_json(out, &v)?;
    } else {
        let summary = Summary {
            lint_errors,
            lint_warnings: report.count(Severity::Warning),
            tags: &tags,
            skipped: &skipped,
            verified,
        };
        table(&model, &summary, &result, out)?;
    }
    Ok(if verified { 0 } else { 1 })
}

/// Everything of the verdict besides the cross-check itself.
struct Summary<'a> {
    lint_errors: usize,
    lint_warnings: usize,
    tags: &'a Result<usize, semdyn::dynamics::check::TagCheckError>,
    skipped: &'a [String],
    verified: bool,
}

fn table(
    model: &Model,
    summary: &Summary<'_>,
    r: &CrossCheck,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let Summary {
        lint_errors,
        lint_warnings,
        tags,
        skipped,
        verified,
    } = *summary;
    writeln!(
        out,
        "semdyn check: {} ({} DOF), {} states, seed {}, engines: {}",
        model.name,
        model.dof(),
        r.states,
        r.seed,
        r.engines.join(", ")
    )?;
    for s in skipped {
        writeln!(out, "  (skipped: {s})")?;
    }
    writeln!(out, "lint: {lint_errors} errors, {lint_warnings} warnings")?;
    match tags {
        Ok(n) => writeln!(
            out,
            "semantic tags: {n} link frames chain from the root (checked twin)"
        )?,
        Err(e) => writeln!(out, "semantic tags: FAILED: {e}")?,
    }
    writeln!(out)?;
    writeln!(
        out,
        "{:<26} {:<13} {:>11} {:>11} {:>6}  ok",
        "quantity", "engine", "max abs", "max rel", "joint"
    )?;
    for row in &r.rows {
        writeln!(
            out,
            "{:<26} {:<13} {:>11.3e} {:>11.3e} {:>6}  {}",
            row.quantity,
            row.engine,
            row.max_abs,
            row.max_rel,
            row.joint + 1,
            if row.agrees() { "yes" } else { "NO" }
        )?;
    }
    writeln!(out)?;
    if verified {
        writeln!(
            out,
            "verdict: verified (every quantity within {TOLERANCE:e} relative)"
        )?;
    } else if r.engines.len() < 2 {
        writeln!(
            out,
            "verdict: not verified (only the {} engine ran: nothing to cross-check)",
            r.engines.join(", ")
        )?;
    } else if let Err(e) = tags {
        writeln!(out, "verdict: not verified (semantic tags: {e})")?;
    } else if lint_errors > 0 {
        writeln!(
            out,
            "verdict: not verified ({lint_errors} lint errors; run semdyn lint)"
        )?;
    } else if let Some(w) = r.worst() {
        writeln!(
            out,
            "verdict: not verified ({} of {} disagrees by {:.3e} relative at joint {})",
            w.quantity,
            w.engine,
            w.max_rel,
            w.joint + 1
        )?;
    }
    Ok(())
}
