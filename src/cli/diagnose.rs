//! `semdyn diagnose MODEL --against REF ...`: which catalogued convention mistake, on
//! which link or joint, explains the difference between a model and another model or
//! a table of another side's numbers. Exit 0 when every reference agrees, 1 when one
//! is explained or unexplained, 2 for unreadable input.

use std::io::Write;
use std::path::{Path, PathBuf};

use semdyn::diagnose::{
    DiagnoseError, Diagnosis, Options as Search, Progress, Reference, Verdict, diagnose_between,
    diagnose_with_progress,
};
use semdyn::formats::Format;
use semdyn::formats::table::StateTable;
use semdyn::model::Model;
use semdyn::report::diagnosis;

use super::{CliError, ModelFormat, load};

/// How `semdyn diagnose` runs.
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The model file (URDF, or TOML with a `format` key).
    pub model: PathBuf,
    /// A reference: another model of the same robot (any format semdyn reads), or a
    /// table of states with the other side's `tau.<joint>`, `g.<joint>` and/or
    /// `M.<joint>.<joint>` (the CSV or JSON of `semdyn eval`'s states). Repeat for
    /// several; they are also diagnosed against each other when they disagree.
    #[arg(long, required = true)]
    pub against: Vec<PathBuf>,
    /// Read MODEL in this format instead of detecting it.
    #[arg(long, value_enum)]
    pub format: Option<ModelFormat>,
    /// Print JSON instead of Markdown.
    #[arg(long)]
    pub json: bool,
    /// Write the Markdown report here, with one SVG plot per joint in `<stem>-plots/`
    /// beside it.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// The largest difference taken as agreement (N·m; default 10⁻⁵ of the torque
    /// scale, at least 10⁻⁵).
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// Single mistakes only (no pairs).
    #[arg(long)]
    pub singles: bool,
    /// States drawn when a reference is a model.
    #[arg(long, default_value_t = 64)]
    pub states: usize,
    /// Their seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The convention of the tables' angles and torques: `model` (as the model reads
    /// them) or `raw` (the youBot driver's raw angles and directions, as `semdyn
    /// gravcomp --log` writes them: taken to each youBot model's own convention
    /// through the quick-reference candle offsets, store angles for the store model).
    #[arg(long, value_enum, default_value_t = TableAngles::Model)]
    pub table_angles: TableAngles,
}

/// The convention of a table's angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TableAngles {
    /// The model's own.
    Model,
    /// The youBot driver's raw angles and torque directions.
    Raw,
}

/// `table` in `model`'s convention: raw youBot angles taken to store angles when the
/// model reads store angles (its candle is at `q = 0`).
fn in_convention(
    model: &Model,
    table: &StateTable,
    angles: TableAngles,
) -> Result<StateTable, CliError> {
    use semdyn::youbot::angles::{CandleOffsets, JointTorques, Raw, RawAngles};
    use semdyn::youbot::reference::store_reference;
    if angles == TableAngles::Model {
        return Ok(table.clone());
    }
    let not_youbot = || CliError::NotYoubot {
        model: model.name.clone(),
    };
    let reference = store_reference(model)
        .ok_or_else(not_youbot)?
        .map_err(CliError::Convert)?;
    if reference.q_model.iter().any(|q| *q != 0.0) {
        return Ok(table.clone()); // the model reads raw angles itself
    }
    let offsets = CandleOffsets::quick_reference();
    let joints: Vec<String> = (1..=5).map(|k| format!("arm_joint_{k}")).collect();
    let t = table.in_order(&joints).map_err(|error| CliError::Table {
        path: PathBuf::from("(table)"),
        error,
    })?;
    let five = |v: &[f64]| -> [f64; 5] { std::array::from_fn(|k| v[k]) };
    let mut out = t.clone();
    for r in &mut out.rows {
        let q = RawAngles::try_new(five(&r.q)).map_err(CliError::Angle)?;
        r.q = q.to_store(&offsets).as_array().to_vec();
        let flip = |v: &mut Vec<f64>| -> Result<(), CliError> {
            let t = JointTorques::<Raw>::try_new(five(v)).map_err(CliError::Angle)?;
            *v = t.to_store().as_array().to_vec();
            Ok(())
        };
        for v in [&mut r.qd, &mut r.qdd] {
            // Rates turn with the angles' directions, as torques do.
            flip(v)?;
        }
        if let Some(v) = r.tau.as_mut() {
            flip(v)?;
        }
        if let Some(v) = r.g.as_mut() {
            flip(v)?;
        }
    }
    Ok(out)
}

/// A reference as read.
enum Read {
    Model(Model),
    Table(StateTable),
}

fn read_reference(path: &Path) -> Result<Read, CliError> {
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Model {
        path: path.to_path_buf(),
        error: semdyn::formats::FormatError::Io {
            path: path.display().to_string(),
            source,
        },
    })?;
    if Format::detect(&text).is_some() {
        return load(path, None).map(Read::Model);
    }
    StateTable::parse(&text)
        .map(Read::Table)
        .map_err(|error| CliError::Table {
            path: path.to_path_buf(),
            error,
        })
}

fn failed(path: &Path, e: DiagnoseError) -> CliError {
    match e {
        DiagnoseError::Table(error) => CliError::Table {
            path: path.to_path_buf(),
            error,
        },
        other => CliError::Diagnose {
            path: path.to_path_buf(),
            error: other,
        },
    }
}

/// Runs the command; progress goes to `err`.
pub fn run(opt: &Options, out: &mut dyn Write, err: &mut dyn Write) -> Result<u8, CliError> {
    let model = load(&opt.model, opt.format.map(Into::into))?;
    let search = Search {
        tolerance: opt.tolerance,
        pairs: !opt.singles,
        states: opt.states,
        seed: opt.seed,
        ..Search::default()
    };
    let references = opt
        .against
        .iter()
        .map(|p| read_reference(p))
        .collect::<Result<Vec<_>, _>>()?;
    let mut diagnoses: Vec<(String, Diagnosis)> = Vec::new();
    for (path, r) in opt.against.iter().zip(&references) {
        let reference = match r {
            Read::Model(m) => youbot_pairing(&model, m)
                .map_or_else(|| Reference::Model(m.clone()), Reference::Paired),
            Read::Table(t) => Reference::Table(in_convention(&model, t, opt.table_angles)?),
        };
        let mut progress = |p: Progress| {
            let _ = writeln!(
                err,
                "diagnose {}: {} {}/{}",
                path.display(),
                p.stage,
                p.done,
                p.total
            );
        };
        let d = diagnose_with_progress(&model, &reference, &search, &mut progress)
            .map_err(|e| failed(path, e))?;
        diagnoses.push((path.display().to_string(), d));
    }
    // Tables that disagree with each other, and a table against a reference model.
    let mut comparisons: Vec<(String, String, Diagnosis)> = Vec::new();
    for i in 0..references.len() {
        for j in 0..references.len() {
            if let (Read::Table(t), Read::Model(m)) = (&references[i], &references[j]) {
                let d = diagnose_with_progress(
                    m,
                    &Reference::Table(in_convention(m, t, opt.table_angles)?),
                    &search,
                    &mut |_| {},
                )
                .map_err(|e| failed(&opt.against[i], e))?;
                comparisons.push((
                    opt.against[j].display().to_string(),
                    opt.against[i].display().to_string(),
                    d,
                ));
            }
            if j <= i {
                continue;
            }
            let (Read::Table(a), Read::Table(b)) = (&references[i], &references[j]) else {
                continue;
            };
            if diagnoses[i].1.verdict == Verdict::Agree && diagnoses[j].1.verdict == Verdict::Agree
            {
                continue;
            }
            match diagnose_between(&model, a, b, &search) {
                Ok(d) => comparisons.push((
                    opt.against[i].display().to_string(),
                    opt.against[j].display().to_string(),
                    d,
                )),
                Err(DiagnoseError::NotReproduced) => {
                    let _ = writeln!(
                        err,
                        "{} is unexplained: not compared with {}",
                        opt.against[j].display(),
                        opt.against[i].display()
                    );
                }
                Err(e) => return Err(failed(&opt.against[i], e)),
            }
        }
    }
    let title = |against: &str| format!("Diagnosis: `{}` against `{against}`", opt.model.display());
    if let Some(report) = &opt.report {
        let mut text = String::new();
        for (k, (against, d)) in diagnoses.iter().enumerate() {
            let stem = report
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_else(|| "diagnosis".to_string());
            // The plots in a directory beside the report.
            let folder = format!("{stem}-plots");
            let dir = report.parent().unwrap_or(Path::new("")).join(&folder);
            std::fs::create_dir_all(&dir)?;
            let mut files = Vec::new();
            for s in &d.series {
                let name = format!("{k}-{}.svg", safe(&s.joint));
                std::fs::write(dir.join(&name), diagnosis::svg(s))?;
                files.push(format!("{folder}/{name}"));
            }
            text.push_str(&diagnosis::markdown(d, &title(against), Some(&files)));
            text.push('\n');
        }
        for (a, b, d) in &comparisons {
            text.push_str(&diagnosis::markdown(
                d,
                &format!("Comparison: `{a}` against `{b}`"),
                None,
            ));
            text.push('\n');
        }
        std::fs::write(report, text)?;
    }
    if opt.json {
        let (first, d) = &diagnoses[0];
        let mut v = diagnosis::json(d);
        v["model"] = serde_json::json!(opt.model.display().to_string());
        v["against"] = serde_json::json!(first);
        if diagnoses.len() > 1 {
            v["diagnoses"] = diagnoses
                .iter()
                .map(|(a, d)| {
                    let mut x = diagnosis::json(d);
                    x["against"] = serde_json::json!(a);
                    x
                })
                .collect();
            v["comparisons"] = comparisons
                .iter()
                .map(|(a, b, d)| {
                    let mut x = diagnosis::json(d);
                    x["first"] = serde_json::json!(a);
                    x["second"] = serde_json::json!(b);
                    x
                })
                .collect();
        }
        super::print_json(out, &v)?;
    } else {
        for (against, d) in &diagnoses {
            writeln!(out, "{}", diagnosis::markdown(d, &title(against), None))?;
        }
        for (a, b, d) in &comparisons {
            writeln!(
                out,
                "{}",
                diagnosis::markdown(d, &format!("Comparison: `{a}` against `{b}`"), None)
            )?;
        }
    }
    let all_agree = diagnoses.iter().all(|(_, d)| d.verdict == Verdict::Agree);
    Ok(if all_agree { 0 } else { 1 })
}

/// Two youBot arms compared in the candle pose, each read in its own joint
/// convention (store angles, or the description's raw angles).
fn youbot_pairing(model: &Model, reference: &Model) -> Option<semdyn::model::lint::Reference> {
    use semdyn::youbot::reference::store_reference;
    let ours = store_reference(model)?.ok()?;
    let theirs = store_reference(reference)?.ok()?;
    Some(semdyn::model::lint::Reference {
        model: reference.clone(),
        q_reference: theirs.q_model,
        description: format!("`{}`", reference.name),
        ..ours
    })
}

fn safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}
