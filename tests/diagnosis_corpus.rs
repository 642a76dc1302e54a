//! The scored corpus: every mutant of `tests/data/diagnosis/` (written by
//! `conformance/diagnosis/generate.py` with the real Pinocchio) diagnosed both ways,
//! the original model against the mutant's Pinocchio table and the mutant model
//! against the original's, scored, and the confusion matrix written to
//! `reports/diagnosis.md`.
//!
//! A mutant is detected exactly when its largest difference exceeds the stated
//! tolerance (the verdict is `agree` otherwise); those within it are listed. Targets:
//! the top cause
//! right (kind and subject, or the right one listed as indistinguishable) in ≥ 95 % of
//! single mistakes and ≥ 80 % of pairs (both named); every control `agree`; mistakes
//! outside the catalogue `unexplained` in ≥ 90 %.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use semdyn::diagnose::{Diagnosis, Options, Reference, Verdict, diagnose};
use semdyn::formats::table::{StateRow, StateTable};
use semdyn::model::Model;

#[derive(serde::Deserialize)]
struct Corpus {
    model: String,
    pinocchio: String,
    states: States,
    tau: Vec<Vec<f64>>,
    g: Vec<Vec<f64>>,
    mutants: Vec<Mutant>,
}

#[derive(serde::Deserialize)]
struct States {
    joints: Vec<String>,
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    qdd: Vec<Vec<f64>>,
}

#[derive(serde::Deserialize)]
struct Mistake {
    kind: String,
    subject: Vec<String>,
}

#[derive(serde::Deserialize)]
struct Edit {
    element: String,
    name: String,
    path: String,
    attribute: String,
    value: String,
}

#[derive(serde::Deserialize)]
struct Mutant {
    id: String,
    class: String,
    mistakes: Vec<Mistake>,
    what: String,
    edits: Vec<Edit>,
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    parts: Vec<String>,
    tau: Vec<Vec<f64>>,
    g: Vec<Vec<f64>>,
}

fn table(s: &States, tau: &[Vec<f64>], g: &[Vec<f64>]) -> StateTable {
    StateTable {
        joints: s.joints.clone(),
        rows: (0..s.q.len())
            .map(|k| StateRow {
                q: s.q[k].clone(),
                qd: s.qd[k].clone(),
                qdd: s.qdd[k].clone(),
                tau: Some(tau[k].clone()),
                g: Some(g[k].clone()),
                ..StateRow::default()
            })
            .collect(),
    }
}

/// `text` with every edit's attribute set (the attributes exist in the normalised
/// original).
fn edited(text: &str, edits: &[Edit]) -> String {
    let doc = roxmltree::Document::parse(text).expect("original.urdf parses");
    let mut spans: Vec<(std::ops::Range<usize>, &str)> = Vec::new();
    for e in edits {
        let el = doc
            .root_element()
            .children()
            .find(|n| {
                n.has_tag_name(e.element.as_str()) && n.attribute("name") == Some(e.name.as_str())
            })
            .unwrap_or_else(|| panic!("{} {} in the original", e.element, e.name));
        let target = e.path.split('/').fold(el, |node, tag| {
            node.children()
                .find(|n| n.has_tag_name(tag))
                .unwrap_or_else(|| panic!("{} under {} {}", e.path, e.element, e.name))
        });
        let a = target
            .attributes()
            .find(|a| a.name() == e.attribute)
            .unwrap_or_else(|| panic!("{} of {}", e.attribute, e.path));
        spans.push((a.range_value(), e.value.as_str()));
    }
    spans.sort_by_key(|(r, _)| std::cmp::Reverse(r.start));
    let mut out = text.to_string();
    for (r, v) in spans {
        out.replace_range(r, v);
    }
    out
}

/// Whether `d`'s best explanation names `m` (kind and subject, or as
/// indistinguishable).
fn names(d: &Diagnosis, m: &Mistake) -> bool {
    let same = |a: &[String], b: &[String]| {
        let (mut a, mut b) = (a.to_vec(), b.to_vec());
        a.sort();
        b.sort();
        a == b
    };
    d.causes.iter().filter(|c| c.explanation == 0).any(|c| {
        (c.kind.id() == m.kind && same(&c.subject, &m.subject))
            || c.indistinguishable_from
                .iter()
                .any(|a| a.kind.id() == m.kind && same(&a.subject, &m.subject))
    })
}

#[derive(Default)]
struct Score {
    cases: usize,
    right: usize,
}

impl Score {
    fn rate(&self) -> f64 {
        if self.cases == 0 {
            1.0
        } else {
            self.right as f64 / self.cases as f64
        }
    }
}

fn corpus_dirs() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/diagnosis");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&root)
        .expect("tests/data/diagnosis")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("corpus.json").exists())
        .collect();
    dirs.sort();
    dirs
}

#[test]
fn the_corpus_is_diagnosed_to_target_both_ways() {
    let mut scores: BTreeMap<&str, Score> = BTreeMap::new();
    // true kind → (top kind or verdict) → count.
    let mut confusion: BTreeMap<String, BTreeMap<String, usize>> = BTreeMap::new();
    let mut misses: Vec<String> = Vec::new();
    let mut undetected: Vec<String> = Vec::new();
    let mut models = Vec::new();
    let mut pinocchio = String::new();
    for dir in corpus_dirs() {
        let corpus: Corpus =
            serde_json::from_str(&std::fs::read_to_string(dir.join("corpus.json")).unwrap())
                .unwrap();
        pinocchio = corpus.pinocchio.clone();
        let text = std::fs::read_to_string(dir.join("original.urdf")).unwrap();
        let original: Model = semdyn::formats::urdf::read(&text).expect("original reads");
        let reference = table(&corpus.states, &corpus.tau, &corpus.g);
        models.push(format!(
            "{} ({} mutants)",
            corpus.model,
            corpus.mutants.len()
        ));
        for m in &corpus.mutants {
            let mut mutant = semdyn::formats::urdf::read(&edited(&text, &m.edits))
                .unwrap_or_else(|e| panic!("{}: {e}", m.id));
            if let Some(g) = m.gravity {
                mutant.gravity = nalgebra::Vector3::from(g);
            }
            let theirs = table(&corpus.states, &m.tau, &m.g);
            for (way, model, t) in [
                ("original ← mutant's table", &original, &theirs),
                ("mutant ← original's table", &mutant, &reference),
            ] {
                let d = diagnose(model, &Reference::Table(t.clone()), &Options::default())
                    .unwrap_or_else(|e| panic!("{} {way}: {e}", m.id));
                let top = d.causes.first().map_or(d.verdict.name().to_string(), |c| {
                    if d.verdict == Verdict::Explained {
                        c.kind.id().to_string()
                    } else {
                        "unexplained".to_string()
                    }
                });
                let label = |what: &str| format!("{} `{}` ({way}): {what}", m.id, m.what);
                match m.class.as_str() {
                    "single" | "pair" => {
                        if d.verdict == Verdict::Agree {
                            undetected.push(label(&format!(
                                "agree, largest difference {:.3e} ≤ tolerance {:.3e}",
                                d.max_abs_difference, d.tolerance
                            )));
                            continue;
                        }
                        // A pair names each of its mistakes that changes the torques on its own.
                        let effect = |k: usize| {
                            m.parts
                                .get(k)
                                .and_then(|id| corpus.mutants.iter().find(|x| &x.id == id))
                                .is_none_or(|single| {
                                    let diff = |a: &[Vec<f64>], b: &[Vec<f64>]| {
                                        a.iter()
                                            .flatten()
                                            .zip(b.iter().flatten())
                                            .fold(0.0f64, |x, (p, q)| x.max((p - q).abs()))
                                    };
                                    diff(&single.tau, &corpus.tau).max(diff(&single.g, &corpus.g))
                                        > d.tolerance
                                })
                        };
                        let ok = d.verdict == Verdict::Explained
                            && m.mistakes
                                .iter()
                                .enumerate()
                                .all(|(k, x)| !effect(k) || names(&d, x));
                        let s = scores
                            .entry(if m.class == "single" {
                                "single"
                            } else {
                                "pair"
                            })
                            .or_default();
                        s.cases += 1;
                        s.right += ok as usize;
                        if m.class == "single" {
                            *confusion
                                .entry(m.mistakes[0].kind.clone())
                                .or_default()
                                .entry(top.clone())
                                .or_default() += 1;
                        }
                        if !ok {
                            let got: Vec<String> = d
                                .causes
                                .iter()
                                .filter(|c| c.explanation == 0)
                                .map(|c| format!("{} {:?}", c.kind, c.subject))
                                .collect();
                            misses.push(label(&format!(
                                "{} → {}: {}",
                                m.mistakes
                                    .iter()
                                    .map(|x| format!("{} {:?}", x.kind, x.subject))
                                    .collect::<Vec<_>>()
                                    .join(" + "),
                                d.verdict.name(),
                                got.join(" + ")
                            )));
                        }
                    }
                    "control" => {
                        let s = scores.entry("control").or_default();
                        s.cases += 1;
                        s.right += (d.verdict == Verdict::Agree) as usize;
                        if d.verdict != Verdict::Agree {
                            misses.push(label(&format!("control → {top}")));
                        }
                    }
                    _ => {
                        if d.verdict == Verdict::Agree {
                            continue;
                        }
                        let s = scores.entry("outside").or_default();
                        s.cases += 1;
                        s.right += (d.verdict == Verdict::Unexplained) as usize;
                        *confusion
                            .entry("(outside the catalogue)".to_string())
                            .or_default()
                            .entry(top.clone())
                            .or_default() += 1;
                        if d.verdict != Verdict::Unexplained {
                            misses.push(label(&format!(
                                "outside → {top} {:?}",
                                d.causes.first().map(|c| &c.subject)
                            )));
                        }
                    }
                }
            }
        }
    }
    let report = render(
        &scores,
        &confusion,
        &misses,
        &undetected,
        &models,
        &pinocchio,
    );
    std::fs::write(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("reports/diagnosis.md"),
        &report,
    )
    .unwrap();
    let rate = |k: &str| scores.get(k).map_or(1.0, Score::rate);
    assert!(
        rate("single") >= 0.95,
        "single {:.3}\n{report}",
        rate("single")
    );
    assert!(rate("pair") >= 0.80, "pair {:.3}\n{report}", rate("pair"));
    assert!(
        rate("control") == 1.0,
        "control {:.3}\n{report}",
        rate("control")
    );
    assert!(
        rate("outside") >= 0.90,
        "outside {:.3}\n{report}",
        rate("outside")
    );
}

fn render(
    scores: &BTreeMap<&str, Score>,
    confusion: &BTreeMap<String, BTreeMap<String, usize>>,
    misses: &[String],
    undetected: &[String],
    models: &[String],
    pinocchio: &str,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# The diagnosis, scored\n");
    let _ = writeln!(
        s,
        "Generated by `cargo test --release --test diagnosis_corpus` from `tests/data/diagnosis/` (written by `conformance/diagnosis/generate.py`: mutants made as URDF edits, their torques by Pinocchio {pinocchio}). Every mutant is diagnosed both ways: the original model against the mutant's table, and the mutant model against the original's. Models: {}.\n",
        models.join(", ")
    );
    let _ = writeln!(s, "| class | cases | right | rate | target |");
    let _ = writeln!(s, "|---|---|---|---|---|");
    let targets = [
        ("single", "≥ 95 %: the top cause's kind and subject"),
        ("pair", "≥ 80 %: both named"),
        ("control", "all `agree`"),
        ("outside", "≥ 90 % `unexplained`"),
    ];
    for (k, t) in targets {
        if let Some(x) = scores.get(k) {
            let _ = writeln!(
                s,
                "| {k} | {} | {} | {:.1} % | {t} |",
                x.cases,
                x.right,
                100.0 * x.rate()
            );
        }
    }
    let _ = writeln!(
        s,
        "\nMutants whose effect stays within the tolerance (reported `agree`, not scored): {}.",
        undetected.len()
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "## Confusion matrix (single mistakes, and mistakes outside the catalogue)\n"
    );
    let mut columns: Vec<String> = confusion.values().flat_map(|r| r.keys().cloned()).collect();
    columns.sort();
    columns.dedup();
    let _ = writeln!(
        s,
        "| true kind \\ top-ranked | {} |",
        columns
            .iter()
            .map(|c| format!("`{c}`"))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(s, "|---|{}", "---|".repeat(columns.len()));
    for (k, row) in confusion {
        let cells: Vec<String> = columns
            .iter()
            .map(|c| row.get(c).map_or(String::new(), |n| n.to_string()))
            .collect();
        let _ = writeln!(s, "| `{k}` | {} |", cells.join(" | "));
    }
    let _ = writeln!(s, "\n## Misses\n");
    if misses.is_empty() {
        let _ = writeln!(s, "None.");
    }
    for m in misses {
        let _ = writeln!(s, "- {m}");
    }
    if !undetected.is_empty() {
        let _ = writeln!(s, "\n## Within the tolerance\n");
        for m in undetected {
            let _ = writeln!(s, "- {m}");
        }
    }
    s
}

/// One mutant, printed: `DIAGNOSIS_ID=panda7-012 cargo test --release --test
/// diagnosis_corpus one -- --ignored --nocapture`.
#[test]
#[ignore]
fn one() {
    let Ok(id) = std::env::var("DIAGNOSIS_ID") else {
        return;
    };
    for dir in corpus_dirs() {
        let corpus: Corpus =
            serde_json::from_str(&std::fs::read_to_string(dir.join("corpus.json")).unwrap())
                .unwrap();
        let text = std::fs::read_to_string(dir.join("original.urdf")).unwrap();
        let Some(m) = corpus.mutants.iter().find(|m| m.id == id) else {
            continue;
        };
        let original = semdyn::formats::urdf::read(&text).unwrap();
        let mut mutant = semdyn::formats::urdf::read(&edited(&text, &m.edits)).unwrap();
        if let Some(g) = m.gravity {
            mutant.gravity = nalgebra::Vector3::from(g);
        }
        let reference = table(&corpus.states, &corpus.tau, &corpus.g);
        let theirs = table(&corpus.states, &m.tau, &m.g);
        for (model, t) in [(&original, &theirs), (&mutant, &reference)] {
            let d = diagnose(model, &Reference::Table(t.clone()), &Options::default()).unwrap();
            println!(
                "{}",
                semdyn::report::diagnosis::markdown(&d, &format!("{id}: {}", m.what), None)
            );
        }
    }
}
