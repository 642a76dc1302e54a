//! The referee's report: each quantity compared, the answers that went wrong, and
//! what explains a difference; as the message of a failed assertion
//! ([`Display`](core::fmt::Display)) and as JSON ([`Report::json`]).

use std::fmt::Write as _;

use serde_json::{Value as Json, json};

use super::boundary::BoundaryMistake;
use super::quantity::Quantity;
use crate::diagnose::{self, Diagnosis, Kind, Parameter};

/// What went wrong in one answer of the code under test.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Problem {
    /// The code failed.
    Failed {
        /// The quantity.
        quantity: Quantity,
        /// The state (index).
        state: usize,
        /// The link, for poses and Jacobians.
        link: Option<String>,
        /// The code's message.
        message: String,
    },
    /// The answer has another shape.
    Shape {
        /// The quantity.
        quantity: Quantity,
        /// The state.
        state: usize,
        /// The link, for poses and Jacobians.
        link: Option<String>,
        /// The shape expected (`5`, `5×5`, `6×5`).
        expected: String,
    },
    /// The code answered at an earlier state and says it does not compute this one.
    Missing {
        /// The quantity.
        quantity: Quantity,
        /// The state.
        state: usize,
        /// The link, for poses and Jacobians.
        link: Option<String>,
    },
    /// The answer has an entry that is not finite.
    NotFinite {
        /// The quantity.
        quantity: Quantity,
        /// The state.
        state: usize,
        /// The link, for poses and Jacobians.
        link: Option<String>,
    },
}

impl core::fmt::Display for Problem {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let at = |link: &Option<String>| {
            link.as_ref()
                .map_or(String::new(), |l| format!(" of link `{l}`"))
        };
        match self {
            Problem::Failed {
                quantity,
                state,
                link,
                message,
            } => write!(
                f,
                "{}{} at state {state} failed: {message}",
                quantity.name(),
                at(link)
            ),
            Problem::Shape {
                quantity,
                state,
                link,
                expected,
            } => write!(
                f,
                "{}{} at state {state} does not have the shape {expected}",
                quantity.name(),
                at(link)
            ),
            Problem::Missing {
                quantity,
                state,
                link,
            } => write!(
                f,
                "{}{} at state {state} is not computed, though an earlier state's was",
                quantity.name(),
                at(link)
            ),
            Problem::NotFinite {
                quantity,
                state,
                link,
            } => write!(
                f,
                "{}{} at state {state} is not finite",
                quantity.name(),
                at(link)
            ),
        }
    }
}

/// The code's numbers against one library's for the states of a shipped case.
#[derive(Clone, Debug, PartialEq)]
pub struct OracleCheck {
    /// The library (`pinocchio`, `kdl`, `mujoco`).
    pub oracle: String,
    /// Its version.
    pub version: Option<String>,
    /// The largest difference of the code's numbers from the library's.
    pub max_abs: f64,
    /// The largest difference of semdyn's from the library's (a library that reads
    /// the model its own way, as KDL's chain, differs from both).
    pub semdyn_max_abs: f64,
}

/// One quantity compared.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The quantity.
    pub quantity: Quantity,
    /// States compared.
    pub states: usize,
    /// The largest absolute difference from semdyn's.
    pub max_abs: f64,
    /// The tolerance.
    pub tolerance: f64,
    /// The state of the largest difference.
    pub worst_state: usize,
    /// Where in that state (a joint, `M[j, k]`, a link's entry).
    pub worst_entry: String,
    /// Whether every state agreed within the tolerance.
    pub agrees: bool,
    /// Against the libraries' numbers (a shipped case's states).
    pub oracles: Vec<OracleCheck>,
}

/// The largest difference of one quantity before and after an explanation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Residuals {
    /// The quantity.
    pub quantity: Quantity,
    /// Before.
    pub before: f64,
    /// After.
    pub after: f64,
}

/// A mistake at the boundary and what it leaves.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryFinding {
    /// The mistake.
    pub mistake: BoundaryMistake,
    /// Per differing quantity.
    pub residuals: Vec<Residuals>,
    /// Whether it accounts for every difference (within the tolerance).
    pub explains: bool,
}

/// A catalogued kinematic mistake behind a pose or Jacobian difference.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicCause {
    /// The kind.
    pub kind: Kind,
    /// The joints or links.
    pub subject: Vec<String>,
    /// Its parameters.
    pub parameters: Vec<Parameter>,
    /// Per differing quantity.
    pub residuals: Vec<Residuals>,
}

/// What explains the difference.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Finding {
    /// Everything agrees.
    Agrees,
    /// A mistake at the boundary explains it.
    Boundary(BoundaryFinding),
    /// A catalogued mistake in the code's model explains it (after a boundary
    /// mistake, when one is given).
    Model {
        /// A boundary mistake corrected first.
        boundary: Option<BoundaryFinding>,
        /// The diagnosis of the dynamics.
        diagnosis: Box<Diagnosis>,
    },
    /// A catalogued kinematic mistake explains the pose or Jacobian difference.
    Kinematic(KinematicCause),
    /// Nothing catalogued explains it: the best partial explanations.
    Unexplained {
        /// The best boundary candidate.
        boundary: Option<BoundaryFinding>,
        /// The diagnosis of the dynamics, when the dynamics differ.
        diagnosis: Option<Box<Diagnosis>>,
    },
    /// The code failed or answered in another shape: nothing to diagnose.
    Problems,
}

/// The referee's report.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The code's name.
    pub engine: String,
    /// The model's name (the case's, for a shipped case).
    pub model: String,
    /// States asked about.
    pub states: usize,
    /// The quantities compared.
    pub checks: Vec<Check>,
    /// The quantities the code does not compute.
    pub not_computed: Vec<Quantity>,
    /// Failed or malformed answers.
    pub problems: Vec<Problem>,
    /// What explains the difference.
    pub finding: Finding,
}

impl Report {
    /// Whether every computed quantity agrees and every answer was well formed.
    pub fn passed(&self) -> bool {
        self.problems.is_empty() && self.checks.iter().all(|c| c.agrees)
    }

    /// The diagnosis of the dynamics, when one was made.
    pub fn diagnosis(&self) -> Option<&Diagnosis> {
        match &self.finding {
            Finding::Model { diagnosis, .. } => Some(diagnosis),
            Finding::Unexplained { diagnosis, .. } => diagnosis.as_deref(),
            _ => None,
        }
    }

    /// The catalogued kind that explains the difference, when one does.
    pub fn kind(&self) -> Option<Kind> {
        match &self.finding {
            Finding::Model { diagnosis, .. } => diagnosis.causes.first().map(|c| c.kind),
            Finding::Kinematic(k) => Some(k.kind),
            _ => None,
        }
    }

    /// The boundary mistake found, when one was.
    pub fn boundary(&self) -> Option<&BoundaryFinding> {
        match &self.finding {
            Finding::Boundary(b) => Some(b),
            Finding::Model { boundary, .. } | Finding::Unexplained { boundary, .. } => {
                boundary.as_ref()
            }
            _ => None,
        }
    }
}

fn short(x: f64) -> String {
    if x == 0.0 {
        "0".to_string()
    } else if (1e-3..1e4).contains(&x.abs()) {
        format!("{x:.4}")
    } else {
        format!("{x:.2e}")
    }
}

fn quantities_text(r: &[Residuals]) -> String {
    let names: Vec<&str> = r.iter().map(|x| x.quantity.describe()).collect();
    names.join(" and ")
}

fn residuals_text(r: &[Residuals]) -> String {
    r.iter()
        .map(|x| {
            format!(
                "{} {} → {} {}",
                x.quantity.name(),
                short(x.before),
                short(x.after),
                x.quantity.unit()
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn subject_text(kind: Kind, subject: &[String], parameters: &[Parameter]) -> String {
    let mut s = match subject.len() {
        0 => "the model".to_string(),
        _ => subject
            .iter()
            .map(|x| format!("`{x}`"))
            .collect::<Vec<_>>()
            .join(" and "),
    };
    let p: Vec<String> = parameters
        .iter()
        .map(|p| match &p.value {
            diagnose::Value::Number(n) => format!("{} = {}", p.name, short(*n)),
            diagnose::Value::Text(t) => format!("{} = {t}", p.name),
        })
        .collect();
    let _ = write!(s, ": {} [{}", kind.describe(), kind.id());
    if !p.is_empty() {
        let _ = write!(s, "; {}", p.join(", "));
    }
    s.push(']');
    s
}

fn diagnosis_text(out: &mut String, d: &Diagnosis) {
    // The table's quantities by their names in the report ("tau" holds the forward
    // dynamics and C·q̇ read as torques too).
    let names: Vec<&str> = d
        .quantities
        .iter()
        .map(|q| Quantity::from_name(q).map_or(*q, Quantity::describe))
        .collect();
    // An explained diagnosis: its explanation; an unexplained one: the best three.
    let shown = if d.verdict == diagnose::Verdict::Explained {
        1
    } else {
        3
    };
    let explained = d.verdict == diagnose::Verdict::Explained;
    let mut lines: Vec<String> = Vec::new();
    for c in d.causes.iter().filter(|c| c.explanation < shown) {
        // A partial explanation that removes nothing is not one.
        if !explained && c.residual_after.max >= 0.99 * c.residual_before.max {
            continue;
        }
        let line = if explained {
            format!(
                "  - your {} match semdyn's if {}: residual {} → {}",
                names.join(" and "),
                subject_text(c.kind, &c.subject, &c.parameters),
                short(c.residual_before.max),
                short(c.residual_after.max),
            )
        } else {
            format!(
                "  - partly, if {}: residual {} → {}",
                subject_text(c.kind, &c.subject, &c.parameters),
                short(c.residual_before.max),
                short(c.residual_after.max),
            )
        };
        if lines.contains(&line) {
            continue;
        }
        lines.push(line.clone());
        let _ = writeln!(out, "{line}");
        let mut alternatives: Vec<String> = Vec::new();
        for a in &c.indistinguishable_from {
            let t = format!("{} on {}", a.kind.id(), a.subject.join(", "));
            if !alternatives.contains(&t) {
                alternatives.push(t);
            }
        }
        if explained && !alternatives.is_empty() {
            let _ = writeln!(
                out,
                "    (these states cannot tell it from: {})",
                alternatives.join("; ")
            );
        }
    }
    if lines.is_empty() {
        let _ = writeln!(out, "  - no catalogued mistake reduces the difference");
    }
}

impl core::fmt::Display for Report {
    /// The message of a failed [`assert_conforms`](super::assert_conforms): each quantity, then the finding.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "`{}` against semdyn on `{}` ({} states): {}",
            self.engine,
            self.model,
            self.states,
            if self.passed() { "conforms" } else { "DIFFERS" }
        );
        for c in &self.checks {
            if c.states == 0 {
                let _ = writeln!(
                    s,
                    "  {:<9} no valid answer in any state (see the problems)",
                    c.quantity.name()
                );
                continue;
            }
            let _ = write!(
                s,
                "  {:<9} {:<8} largest difference {} {}",
                c.quantity.name(),
                if c.agrees { "agrees" } else { "DIFFERS" },
                short(c.max_abs),
                c.quantity.unit(),
            );
            if !c.agrees {
                let _ = write!(s, " at {} in state {}", c.worst_entry, c.worst_state);
            }
            let _ = write!(s, " (tolerance {})", short(c.tolerance));
            if !c.oracles.is_empty() {
                let o: Vec<String> = c
                    .oracles
                    .iter()
                    .map(|o| format!("{} {}", o.oracle, short(o.max_abs)))
                    .collect();
                let _ = write!(s, "; from the libraries: {}", o.join(", "));
            }
            s.push('\n');
        }
        if !self.not_computed.is_empty() {
            let names: Vec<&str> = self.not_computed.iter().map(|q| q.name()).collect();
            let _ = writeln!(s, "  not computed: {}", names.join(", "));
        }
        for p in self.problems.iter().take(8) {
            let _ = writeln!(s, "  problem: {p}");
        }
        if self.problems.len() > 8 {
            let _ = writeln!(s, "  … and {} more problems", self.problems.len() - 8);
        }
        let boundary = |s: &mut String, b: &BoundaryFinding| {
            let _ = writeln!(
                s,
                "  - {} [{}]: residual {}",
                b.mistake,
                b.mistake.id(),
                residuals_text(&b.residuals)
            );
        };
        match &self.finding {
            Finding::Agrees | Finding::Problems => {}
            Finding::Boundary(b) => {
                let _ = writeln!(s, "diagnosis: a mistake at the boundary explains it:");
                boundary(&mut s, b);
            }
            Finding::Model {
                boundary: b,
                diagnosis,
            } => {
                let _ = writeln!(s, "diagnosis:");
                if let Some(b) = b {
                    boundary(&mut s, b);
                }
                diagnosis_text(&mut s, diagnosis);
            }
            Finding::Kinematic(k) => {
                let _ = writeln!(
                    s,
                    "diagnosis:\n  - your {} match semdyn's if {}: residual {}",
                    quantities_text(&k.residuals),
                    subject_text(k.kind, &k.subject, &k.parameters),
                    residuals_text(&k.residuals)
                );
            }
            Finding::Unexplained {
                boundary: b,
                diagnosis,
            } => {
                let _ = writeln!(
                    s,
                    "diagnosis: no catalogued mistake explains the difference; what comes closest:"
                );
                if let Some(b) = b {
                    boundary(&mut s, b);
                }
                match diagnosis {
                    Some(d) => diagnosis_text(&mut s, d),
                    None if b.is_none() => {
                        let _ = writeln!(s, "  - no candidate reduces the difference");
                    }
                    None => {}
                }
            }
        }
        f.write_str(s.trim_end())
    }
}

fn residuals_json(r: &[Residuals]) -> Json {
    Json::Array(
        r.iter()
            .map(|x| json!({"quantity": x.quantity.name(), "before": x.before, "after": x.after}))
            .collect(),
    )
}

fn boundary_json(b: &BoundaryFinding) -> Json {
    let mut m = json!({
        "kind": b.mistake.id(),
        "explanation": b.mistake.to_string(),
        "residuals": residuals_json(&b.residuals),
        "explains": b.explains,
    });
    let extra = match &b.mistake {
        BoundaryMistake::JointOrder { declared, used } => {
            json!({"declared": declared, "used": used})
        }
        BoundaryMistake::AngleUnit { declared, used } => {
            json!({"declared": declared.name(), "used": used.name()})
        }
        BoundaryMistake::AngleZero { offsets, reading } => {
            json!({"offsets": offsets, "reading": format!("{reading:?}")})
        }
        BoundaryMistake::MassMatrixTriangle { filled } => json!({"filled": format!("{filled:?}")}),
        BoundaryMistake::JacobianConvention { declared, used } => json!({
            "declared": format!("{declared:?}"), "used": format!("{used:?}")
        }),
    };
    if let (Json::Object(a), Json::Object(b)) = (&mut m, extra) {
        a.extend(b);
    }
    m
}

impl Report {
    /// The report as JSON: `engine`, `model`, `states`, `passed`, `checks`
    /// (`quantity`, `states`, `max_abs`, `tolerance`, `worst_state`, `worst_entry`,
    /// `agrees`, `oracles`), `not_computed`, `problems`, and `finding` (`kind`:
    /// `agrees`, `boundary`, `model`, `kinematic`, `unexplained` or `problems`, with
    /// the boundary mistake, the diagnosis as `semdyn diagnose --json` gives it, or
    /// the kinematic cause).
    pub fn json(&self) -> Json {
        let finding = match &self.finding {
            Finding::Agrees => json!({"kind": "agrees"}),
            Finding::Problems => json!({"kind": "problems"}),
            Finding::Boundary(b) => json!({"kind": "boundary", "boundary": boundary_json(b)}),
            Finding::Model {
                boundary,
                diagnosis,
            } => json!({
                "kind": "model",
                "boundary": boundary.as_ref().map(boundary_json),
                "diagnosis": crate::report::diagnosis::json(diagnosis),
            }),
            Finding::Kinematic(k) => json!({
                "kind": "kinematic",
                "cause": {
                    "kind": k.kind.id(),
                    "description": k.kind.describe(),
                    "subject": k.subject,
                    "parameters": crate::report::diagnosis::parameters(&k.parameters),
                    "residuals": residuals_json(&k.residuals),
                },
            }),
            Finding::Unexplained {
                boundary,
                diagnosis,
            } => json!({
                "kind": "unexplained",
                "boundary": boundary.as_ref().map(boundary_json),
                "diagnosis": diagnosis.as_deref().map(crate::report::diagnosis::json),
            }),
        };
        json!({
            "engine": self.engine,
            "model": self.model,
            "states": self.states,
            "passed": self.passed(),
            "checks": self.checks.iter().map(|c| json!({
                "quantity": c.quantity.name(),
                "states": c.states,
                "max_abs": c.max_abs,
                "tolerance": c.tolerance,
                "worst_state": c.worst_state,
                "worst_entry": c.worst_entry,
                "agrees": c.agrees,
                "oracles": c.oracles.iter().map(|o| json!({
                    "oracle": o.oracle, "version": o.version,
                    "max_abs": o.max_abs, "semdyn_max_abs": o.semdyn_max_abs,
                })).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "not_computed": self.not_computed.iter().map(|q| q.name()).collect::<Vec<_>>(),
            "problems": self.problems.iter().map(ToString::to_string).collect::<Vec<_>>(),
            "finding": finding,
        })
    }
}
