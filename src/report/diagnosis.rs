//! The diagnosis as JSON, as Markdown, and its per-joint plots as SVG.
//!
//! JSON fields: `verdict`, `tolerance`, `max_abs_difference`, `states`, `moving`,
//! `quantities`, `joints`, `residual_before`, `causes` (ranked: `kind`, `subject`,
//! `parameters`, `residual_before`, `residual_after`, `residual_alone`, `explanation`,
//! `indistinguishable_from` (kinds), `alternatives` (with the state that separates
//! each), `side`, `applied_to`, `fix`, `description`), `no_effect`, and for a model
//! reference `links` (each differing link's masses, CoMs in the root frame, distance
//! and the mistake it looks like).

use std::fmt::Write as _;

use serde_json::{Value as Json, json};

use crate::diagnose::pairing::LinkComparison;
use crate::diagnose::{
    AppliedTo, Cause, Diagnosis, Parameter, Residual, Separation, Series, Value, Verdict,
};

/// Parameters as a JSON object, name to value.
pub(crate) fn parameters(p: &[Parameter]) -> Json {
    let mut m = serde_json::Map::new();
    for x in p {
        let v = match &x.value {
            Value::Number(n) => json!(n),
            Value::Text(t) => json!(t),
        };
        let _ = m.insert(x.name.to_string(), v);
    }
    Json::Object(m)
}

fn residual(r: &Residual) -> Json {
    json!({
        "max": r.max,
        "rms": r.rms,
        "per_joint": r.per_joint.iter().map(|j| json!({"joint": j.joint, "max": j.max, "rms": j.rms})).collect::<Vec<_>>(),
    })
}

fn separation(s: &Option<Separation>) -> Json {
    match s {
        None => Json::Null,
        Some(s) => json!({
            "q": s.q, "qd": s.qd, "qdd": s.qdd,
            "difference": s.difference,
            "needs_motion": s.needs_motion,
        }),
    }
}

/// The kinds a cause cannot be told from, each once.
fn kinds(c: &Cause) -> Vec<&'static str> {
    let mut k: Vec<&'static str> = Vec::new();
    for a in &c.indistinguishable_from {
        if !k.contains(&a.kind.id()) {
            k.push(a.kind.id());
        }
    }
    k
}

fn cause(c: &Cause) -> Json {
    let kinds = kinds(c);
    json!({
        "kind": c.kind.id(),
        "description": c.kind.describe(),
        "subject": c.subject,
        "parameters": parameters(&c.parameters),
        "residual_before": residual(&c.residual_before),
        "residual_after": residual(&c.residual_after),
        "residual_alone": c.residual_alone.as_ref().map(residual),
        "explanation": c.explanation,
        "indistinguishable_from": kinds,
        "alternatives": c.indistinguishable_from.iter().map(|a| json!({
            "kind": a.kind.id(),
            "subject": a.subject,
            "parameters": parameters(&a.parameters),
            "separated_by": separation(&a.separated_by),
        })).collect::<Vec<_>>(),
        "side": c.side.name(),
        "applied_to": match c.applied_to { AppliedTo::Model => "model", AppliedTo::Reference => "reference" },
        "fix": c.fix,
    })
}

/// The diagnosis as a JSON value.
///
/// ```
/// # use semdyn::diagnose::*;
/// # let model = semdyn::formats::read(concat!(env!("CARGO_MANIFEST_DIR"), "/models/synthetic/planar2.urdf").as_ref(), None)?;
/// let states = sample_states(&model, 8, 1, true);
/// let same = predict::table(&model, &states, false)?;
/// let d = diagnose(&model, &Reference::Table(same), &Options::default())?;
/// let j = semdyn::report::diagnosis::json(&d);
/// assert_eq!(j["verdict"], "agree");
/// assert!(j["causes"].as_array().unwrap().is_empty());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn json(d: &Diagnosis) -> Json {
    json!({
        "verdict": d.verdict.name(),
        "tolerance": d.tolerance,
        "max_abs_difference": d.max_abs_difference,
        "states": d.states,
        "moving": d.moving,
        "quantities": d.quantities,
        "joints": d.joints,
        "hypotheses": d.hypotheses,
        "residual_before": residual(&d.residual_before),
        "causes": d.causes.iter().map(cause).collect::<Vec<_>>(),
        "no_effect": d.no_effect.iter().map(|e| json!({"kind": e.kind.id(), "subjects": e.subjects})).collect::<Vec<_>>(),
        "links": d.links.iter().map(link).collect::<Vec<_>>(),
    })
}

fn link(l: &LinkComparison) -> Json {
    json!({
        "link": l.link,
        "reference_link": l.reference_link,
        "mass": l.mass,
        "com": [l.com[0].as_slice(), l.com[1].as_slice()],
        "distance": l.distance,
        "explanation": l.explanation.as_ref().map(|e| json!({
            "kind": e.kind.id(),
            "description": e.kind.describe(),
            "parameters": parameters(&e.parameters),
            "distance_after": e.distance_after,
            "com_fixed": e.com_fixed.as_slice(),
        })),
    })
}

fn params_text(p: &[Parameter]) -> String {
    p.iter()
        .map(|x| match &x.value {
            Value::Number(n) => format!("{} = {}", x.name, short(*n)),
            Value::Text(t) => format!("{} = {t}", x.name),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e5).contains(&x.abs()) {
        format!("{:.6}", x)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        format!("{x:.4e}")
    }
}

fn subject(s: &[String]) -> String {
    if s.is_empty() {
        "(whole model)".to_string()
    } else {
        s.iter()
            .map(|x| format!("`{x}`"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The diagnosis as Markdown under `title`; `plots`: for each joint, the file name of
/// its SVG plot (linked from the report).
pub fn markdown(d: &Diagnosis, title: &str, plots: Option<&[String]>) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {title}\n");
    let verdict = match d.verdict {
        Verdict::Agree => "**agree**: the largest difference is within the tolerance",
        Verdict::Explained => "**explained**: catalogued mistakes account for the difference",
        Verdict::Unexplained => {
            "**unexplained**: no catalogued mistake accounts for the difference; below are the best partial explanations and what each leaves"
        }
    };
    let _ = writeln!(s, "Verdict: {verdict}.\n");
    let _ = writeln!(
        s,
        "- Compared: {} on {} states ({}), {} coordinates.",
        d.quantities.join(", "),
        d.states,
        if d.moving {
            "some moving"
        } else {
            "all at rest"
        },
        d.joints.len()
    );
    let _ = writeln!(
        s,
        "- Largest difference {} (tolerance {}); {} hypotheses scored.\n",
        short(d.max_abs_difference),
        short(d.tolerance),
        d.hypotheses
    );
    let _ = writeln!(s, "## Difference per joint\n");
    let after = d.causes.first().map(|c| &c.residual_after);
    let _ = writeln!(
        s,
        "| joint | max before | RMS before | max after | RMS after |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|");
    for (k, j) in d.residual_before.per_joint.iter().enumerate() {
        let a = after.and_then(|a| a.per_joint.get(k));
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} |",
            j.joint,
            short(j.max),
            short(j.rms),
            a.map_or("–".to_string(), |a| short(a.max)),
            a.map_or("–".to_string(), |a| short(a.rms)),
        );
    }
    if !d.causes.is_empty() {
        let _ = writeln!(s, "\n## Causes, ranked\n");
        let _ = writeln!(
            s,
            "| explanation | kind | subject | parameters | max after | RMS after | indistinguishable from |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for c in &d.causes {
            let kinds = kinds(c);
            let _ = writeln!(
                s,
                "| {} | `{}` | {} | {} | {} | {} | {} |",
                c.explanation + 1,
                c.kind.id(),
                subject(&c.subject),
                params_text(&c.parameters),
                short(c.residual_after.max),
                short(c.residual_after.rms),
                if kinds.is_empty() {
                    "–".to_string()
                } else {
                    kinds.join(", ")
                }
            );
        }
        for c in d.causes.iter().filter(|c| c.explanation == 0) {
            let _ = writeln!(s, "\n### `{}` on {}\n", c.kind.id(), subject(&c.subject));
            let _ = writeln!(s, "{}.", capitalised(c.kind.describe()));
            if !c.parameters.is_empty() {
                let _ = writeln!(s, "Parameters: {}.", params_text(&c.parameters));
            }
            let _ = writeln!(
                s,
                "Side: {} (applied to the {}).",
                c.side.name(),
                match c.applied_to {
                    AppliedTo::Model => "diagnosed model",
                    AppliedTo::Reference => "reference model",
                }
            );
            if let Some(a) = &c.residual_alone {
                let _ = writeln!(s, "Alone it leaves {} (max).", short(a.max));
            }
            for a in &c.indistinguishable_from {
                let how = match &a.separated_by {
                    None => "no probed state separates them".to_string(),
                    Some(sep) => format!(
                        "{} separates them by {} at q = [{}]{}",
                        if sep.needs_motion {
                            "a moving state"
                        } else {
                            "a state"
                        },
                        short(sep.difference),
                        sep.q
                            .iter()
                            .map(|x| short(*x))
                            .collect::<Vec<_>>()
                            .join(", "),
                        if sep.needs_motion {
                            format!(
                                ", q̇ = [{}], q̈ = [{}]",
                                sep.qd
                                    .iter()
                                    .map(|x| short(*x))
                                    .collect::<Vec<_>>()
                                    .join(", "),
                                sep.qdd
                                    .iter()
                                    .map(|x| short(*x))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        } else {
                            String::new()
                        }
                    ),
                };
                let _ = writeln!(
                    s,
                    "- Indistinguishable here from `{}` on {} ({}): {how}.",
                    a.kind.id(),
                    subject(&a.subject),
                    params_text(&a.parameters)
                );
            }
            if let Some(fix) = &c.fix {
                let language = if fix.trim_start().starts_with('<') {
                    "xml"
                } else {
                    "toml"
                };
                let _ = writeln!(
                    s,
                    "\nWhat the model would have to say to match the reference:\n\n```{language}\n{}```",
                    fix
                );
            }
        }
    }
    if !d.links.is_empty() {
        let _ = writeln!(s, "\n## Link by link against the reference model\n");
        let _ = writeln!(
            s,
            "Mass and CoM of each link that differs, in the root frame with both models in the same pose.\n"
        );
        let _ = writeln!(
            s,
            "| link | mass (kg) | reference mass | CoM apart (mm) | looks like | parameters | apart once undone (mm) | the CoM the model should have (link frame, m) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for l in &d.links {
            let (kind, params, after, fixed) = match &l.explanation {
                Some(e) => (
                    format!("`{}`", e.kind.id()),
                    params_text(&e.parameters),
                    short(1000.0 * e.distance_after),
                    format!(
                        "({:.5}, {:.5}, {:.5})",
                        e.com_fixed.x, e.com_fixed.y, e.com_fixed.z
                    ),
                ),
                None => ("–".into(), "–".into(), "–".into(), "–".into()),
            };
            let _ = writeln!(
                s,
                "| `{}` | {} | {} | {} | {kind} | {params} | {after} | {fixed} |",
                l.link,
                short(l.mass[0]),
                short(l.mass[1]),
                short(1000.0 * l.distance)
            );
        }
    }
    if !d.no_effect.is_empty() {
        let _ = writeln!(s, "\n## Without effect on these states\n");
        for e in &d.no_effect {
            let subjects: Vec<String> = e.subjects.iter().map(|x| subject(x)).collect();
            let _ = writeln!(s, "- `{}`: {}", e.kind.id(), subjects.join("; "));
        }
    }
    if let Some(files) = plots {
        let _ = writeln!(s, "\n## Plots\n");
        let _ = writeln!(
            s,
            "The difference model − reference per stacked entry (τ, then g, then M rows, state by state), before (red) and after (blue) the best explanation.\n"
        );
        for (f, series) in files.iter().zip(&d.series) {
            let _ = writeln!(s, "![`{}`]({f})", series.joint);
        }
    }
    s
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

/// One joint's plot: the difference before (red) and after (blue), per entry.
///
/// ```
/// use semdyn::diagnose::Series;
/// let svg = semdyn::report::diagnosis::svg(&Series { joint: "j1".into(), before: vec![1.0, -1.0], after: vec![0.0, 0.0] });
/// assert!(svg.starts_with("<svg") && svg.contains("polyline"));
/// ```
pub fn svg(series: &Series) -> String {
    use super::plot::{Chart, Line};
    Chart {
        title: format!("{} : model − reference", series.joint),
        x: Vec::new(),
        x_label: "entry".into(),
        lines: vec![
            Line::new("before", "red", series.before.clone()),
            Line::new("after", "blue", series.after.clone()),
        ],
        symmetric: true,
    }
    .svg()
}
