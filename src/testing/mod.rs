//! semdyn as the referee in your own tests: your kinematics and dynamics code
//! ([`UserEngine`], or [`Closures`]) against semdyn on a model, over seeded states or
//! the golden states of a shipped case ([`corpus`]); on a difference, the report
//! says which convention mistake explains it ([`Finding`]).
//!
//! ```
//! use semdyn::testing::{Closures, Referee, assert_conforms};
//! // A gravity model of the two-link planar arm written by hand, with link2's mass
//! // read in grams: the assertion fails and names the mistake.
//! let referee = Referee::case("synthetic_planar2")?;
//! let wrong = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
//!     // m1 = 2 kg, m2 = 1.5 kg (typed as 1500), l1 = 0.5 m, CoMs at 0.25 m and 0.2 m.
//!     let mut mine = Closures::new("hand-written").with_gravity(|q| {
//!         let (m1, m2, g) = (2.0, 1500.0, 9.81);
//!         let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
//!         vec![-g * ((m1 * 0.25 + m2 * 0.5) * c1 + m2 * 0.2 * c12), -g * m2 * 0.2 * c12]
//!     });
//!     assert_conforms(&referee, &mut mine);
//! }));
//! let message = *wrong.unwrap_err().downcast::<String>().unwrap();
//! assert!(message.contains("mass_in_grams"), "{message}");
//! # Ok::<(), semdyn::testing::RefereeError>(())
//! ```
//!
//! What is compared: every quantity the code computes (τ, g, M, C·q̇, forward
//! dynamics, link poses and Jacobians), each to a tolerance of 10⁻⁶ of the
//! quantity's largest magnitude over the states (at least 10⁻⁹), or the absolute
//! [`Referee::tolerance`]. On a shipped case the code's numbers are also compared
//! with Pinocchio's, KDL's and MuJoCo's for the same states ([`OracleCheck`]).
//!
//! What is diagnosed, in this order: a mistake at the boundary (the joint order, the
//! angle unit, the Jacobian convention: [`BoundaryMistake`]); a catalogued
//! convention mistake in the code's model ([`crate::diagnose`], on τ, g, M, C·q̇ and
//! forward dynamics); a zero shared by several joints (youBot raw against candle
//! angles); for poses and Jacobians, a catalogued kinematic mistake (a flipped axis,
//! an origin in millimetres, an rpy order). The method is in `docs/testing.md`.

pub mod corpus;
pub mod external;

mod boundary;
mod engine;
mod quantity;
mod report;
mod search;
mod values;

pub use boundary::{BoundaryMistake, ConventionError, Triangle, ZeroReading};
pub use engine::{
    AngleUnit, Answer, Closures, Conventions, JacobianConvention, JacobianRows, NotAnswered,
    UserEngine,
};
pub use quantity::Quantity;
pub use report::{
    BoundaryFinding, Check, Finding, KinematicCause, OracleCheck, Problem, Report, Residuals,
};

use boundary::Declared;
use search::Search;
use values::{Asked, Probe, Reference, Values, compare, oracle_checks};

use crate::diagnose::{self, DiagnoseError};
use crate::dynamics::KinematicsError;
use crate::formats::FormatError;
use crate::model::{LinkId, Model};
use crate::report::conformance::{ConformanceError, Golden};

/// The relative tolerance by default: of the quantity's largest magnitude.
pub const RELATIVE: f64 = 1e-6;
/// The absolute floor of the default tolerance.
pub const FLOOR: f64 = 1e-9;

/// Why the referee could not referee.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RefereeError {
    /// No shipped case has this name.
    #[error("no shipped case is named `{name}` (the cases: {known})")]
    UnknownCase {
        /// The name asked for.
        name: String,
        /// The cases, comma-separated.
        known: String,
    },
    /// The model does not read.
    #[error(transparent)]
    Model(#[from] FormatError),
    /// The golden data does not read or does not fit the model.
    #[error(transparent)]
    Golden(#[from] ConformanceError),
    /// A golden file's joint is not one of its model's.
    #[error("case `{case}`: the golden file's joint `{joint}` is not a movable joint of the model")]
    GoldenJoint {
        /// The case.
        case: String,
        /// The joint.
        joint: String,
    },
    /// The code's declared conventions do not fit the model.
    #[error("`{engine}`: {error}")]
    Conventions {
        /// The engine.
        engine: String,
        /// What does not fit.
        error: ConventionError,
    },
    /// A link asked about is not in the model.
    #[error("no link named `{0}` in the model")]
    UnknownLink(String),
    /// The model has no joint to move.
    #[error("the model has no degree of freedom: nothing to referee")]
    NoDegreesOfFreedom,
    /// No states to ask about (`states(0)`).
    #[error("no states to ask about: ask for at least one")]
    NoStates,
    /// The tolerance is not a finite number ≥ 0.
    #[error("the tolerance {0} is not a finite number ≥ 0")]
    Tolerance(f64),
    /// The code computes none of the quantities.
    #[error("`{engine}` computes none of τ, g, M, C·q̇, forward dynamics, poses or Jacobians")]
    NothingComputed {
        /// The engine.
        engine: String,
    },
    /// semdyn's engines refused a state.
    #[error(transparent)]
    State(#[from] KinematicsError),
    /// The diagnosis could not be made.
    #[error(transparent)]
    Diagnose(#[from] DiagnoseError),
}

/// Where the states come from.
#[derive(Clone, Debug)]
enum States {
    /// Seeded: half at rest, half moving.
    Sampled { count: usize, seed: u64 },
    /// A shipped case's golden states and its libraries' numbers.
    Golden(Box<Golden>),
}

/// The referee: a model, the states to ask about, the tolerance.
///
/// ```
/// use semdyn::testing::Referee;
/// let r = Referee::case("ur5")?;
/// assert_eq!(r.model().dof(), 6);
/// let sampled = Referee::new(r.model().clone()).states(8).seed(3);
/// assert_eq!(sampled.model().name, r.model().name);
/// # Ok::<(), semdyn::testing::RefereeError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Referee {
    model: Model,
    name: String,
    states: States,
    tolerance: Option<f64>,
    options: diagnose::Options,
    links: Option<Vec<String>>,
}

impl Referee {
    /// A referee of `model` over 24 seeded states (seed 1).
    pub fn new(model: Model) -> Referee {
        Referee {
            name: model.name.clone(),
            model,
            states: States::Sampled { count: 24, seed: 1 },
            tolerance: None,
            options: diagnose::Options::default(),
            links: None,
        }
    }

    /// A referee of the shipped case `name` ([`corpus::CASES`]) over its golden states,
    /// with Pinocchio's, KDL's and MuJoCo's numbers for them.
    ///
    /// # Errors
    /// [`RefereeError::UnknownCase`] for a name that is not a case.
    pub fn case(name: &str) -> Result<Referee, RefereeError> {
        let case = corpus::case(name).ok_or_else(|| RefereeError::UnknownCase {
            name: name.to_string(),
            known: corpus::CASES
                .iter()
                .map(|c| c.name)
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        let mut r = Referee::new(case.model()?);
        r.name = case.name.to_string();
        r.states = States::Golden(Box::new(case.golden()?));
        Ok(r)
    }

    /// The model refereed.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Seeded states instead (half at rest, half moving), `count` of them (a shipped
    /// case's referee switches from its golden states, and the libraries' numbers
    /// for them, to these).
    pub fn states(mut self, count: usize) -> Self {
        let seed = match self.states {
            States::Sampled { seed, .. } => seed,
            States::Golden(_) => 1,
        };
        self.states = States::Sampled { count, seed };
        self
    }

    /// The seed of the seeded states (a shipped case's referee switches to seeded
    /// states, without the libraries' numbers).
    pub fn seed(mut self, seed: u64) -> Self {
        let count = match self.states {
            States::Sampled { count, .. } => count,
            States::Golden(_) => 24,
        };
        self.states = States::Sampled { count, seed };
        self
    }

    /// An absolute tolerance for every quantity (and the diagnosis) instead of the
    /// relative default.
    pub fn tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = Some(tolerance);
        self
    }

    /// The links whose poses and Jacobians are asked for (by default every link but
    /// the root).
    pub fn links<S: Into<String>>(mut self, links: impl IntoIterator<Item = S>) -> Self {
        self.links = Some(links.into_iter().map(Into::into).collect());
        self
    }

    /// How to diagnose a dynamics difference.
    pub fn diagnose_options(mut self, options: diagnose::Options) -> Self {
        self.options = options;
        self
    }

    fn probes(&self) -> Result<(Vec<Probe>, Option<Vec<usize>>), RefereeError> {
        let names: Vec<String> = self
            .model
            .movable_joints()
            .map(|j| j.name.clone())
            .collect();
        match &self.states {
            States::Sampled { count, seed } => {
                let t = diagnose::sample_states(&self.model, *count, *seed, false);
                let engine = crate::dynamics::TypedEngine::new(&self.model);
                let mut ws = engine.workspace();
                let mut out = Vec::with_capacity(t.rows.len());
                for r in t.rows {
                    let tau = engine
                        .inverse_dynamics_in(
                            &mut ws,
                            crate::dynamics::JointSlice::positions(&r.q),
                            crate::dynamics::JointSlice::velocities(&r.qd),
                            crate::dynamics::JointSlice::accelerations(&r.qdd),
                        )
                        .map_err(KinematicsError::from)?
                        .as_slice()
                        .to_vec();
                    out.push(Probe {
                        q: r.q,
                        qd: r.qd,
                        qdd: r.qdd,
                        tau,
                    });
                }
                Ok((out, None))
            }
            States::Golden(g) => {
                // The golden order is the model's by name.
                let map: Vec<usize> = names
                    .iter()
                    .map(|n| {
                        g.joints.iter().position(|x| x == n).ok_or_else(|| {
                            RefereeError::GoldenJoint {
                                case: g.case.clone(),
                                joint: n.clone(),
                            }
                        })
                    })
                    .collect::<Result<_, _>>()?;
                let pick = |v: &[f64]| {
                    map.iter()
                        .map(|&k| v.get(k).copied().unwrap_or(0.0))
                        .collect()
                };
                Ok((
                    g.states
                        .iter()
                        .map(|s| Probe {
                            q: pick(&s.q),
                            qd: pick(&s.qd),
                            qdd: pick(&s.qdd),
                            tau: pick(&s.tau),
                        })
                        .collect(),
                    Some(map),
                ))
            }
        }
    }

    /// The links whose poses and Jacobians are asked for, by name (what an external
    /// program is told in the hello).
    ///
    /// # Errors
    /// [`RefereeError::UnknownLink`] for a link [`links`](Self::links) named that
    /// the model does not have.
    pub fn asked_links(&self) -> Result<Vec<String>, RefereeError> {
        Ok(self
            .link_ids()?
            .into_iter()
            .map(|l| self.model.link(l).name.clone())
            .collect())
    }

    fn link_ids(&self) -> Result<Vec<LinkId>, RefereeError> {
        match &self.links {
            None => Ok((1..self.model.links().len()).collect()),
            Some(names) => names
                .iter()
                .map(|n| {
                    self.model
                        .link_id(n)
                        .ok_or_else(|| RefereeError::UnknownLink(n.clone()))
                })
                .collect(),
        }
    }

    /// Runs `engine` on the states and compares; on a difference, diagnoses it.
    ///
    /// # Errors
    /// [`RefereeError`] when the declared conventions do not fit the model, the code
    /// computes nothing, or semdyn cannot evaluate a state.
    pub fn check(&self, engine: &mut dyn UserEngine) -> Result<Report, RefereeError> {
        if self.model.dof() == 0 {
            return Err(RefereeError::NoDegreesOfFreedom);
        }
        if let Some(t) = self.tolerance
            && !(t.is_finite() && t >= 0.0)
        {
            return Err(RefereeError::Tolerance(t));
        }
        if matches!(self.states, States::Sampled { count: 0, .. }) {
            return Err(RefereeError::NoStates);
        }
        let name = engine.name();
        let declared = Declared::new(&self.model, &engine.conventions()).map_err(|error| {
            RefereeError::Conventions {
                engine: name.clone(),
                error,
            }
        })?;
        let (probes, golden_map) = self.probes()?;
        let links = self.link_ids()?;
        let asked = Asked::run(engine, &declared, &probes, &self.model, &links);
        if asked.quantities.is_empty() {
            return Err(RefereeError::NothingComputed { engine: name });
        }
        let reference = Reference::new(&self.model, links);
        let axes = declared.jacobian.axes;
        let ours: Vec<Values> = probes
            .iter()
            .map(|p| reference.values(p, &asked.quantities, axes))
            .collect::<Result<_, _>>()?;
        let tolerances: Vec<(Quantity, f64)> = asked
            .quantities
            .iter()
            .map(|&q| {
                let scale = ours
                    .iter()
                    .filter_map(|v| v.entries(q))
                    .flatten()
                    .fold(0.0f64, |m, x| m.max(x.abs()));
                (q, self.tolerance.unwrap_or((RELATIVE * scale).max(FLOOR)))
            })
            .collect();
        let mut checks = compare(&asked.values, &ours, &tolerances, &declared, &reference);
        if let (States::Golden(g), Some(map)) = (&self.states, &golden_map) {
            oracle_checks(&mut checks, g, map, &asked.values, &ours);
        }
        let mut report = Report {
            engine: name,
            model: self.name.clone(),
            states: probes.len(),
            checks,
            not_computed: Quantity::ALL
                .into_iter()
                .filter(|q| !asked.quantities.contains(q))
                .collect(),
            problems: asked.problems,
            finding: Finding::Agrees,
        };
        // Only a difference in answers given is diagnosed (a quantity never answered
        // well is a problem, not a difference).
        if report.checks.iter().all(|c| c.agrees || c.states == 0) {
            if !report.problems.is_empty() {
                report.finding = Finding::Problems;
            }
            return Ok(report);
        }
        let search = Search {
            referee: self,
            reference: &reference,
            probes: &probes,
            user: &asked.values,
            tolerances: &tolerances,
            declared: &declared,
        };
        report.finding = search.run()?;
        Ok(report)
    }
}

/// Fails the calling test with the report as the message unless `engine` conforms
/// on `referee`'s states ([`Report::passed`]); the message names the mistake.
///
/// # Panics
/// When the code differs, answers badly, or the referee cannot referee.
#[track_caller]
pub fn assert_conforms(referee: &Referee, engine: &mut dyn UserEngine) {
    match referee.check(engine) {
        Ok(r) if r.passed() => {}
        Ok(r) => panic!("{r}"),
        Err(e) => panic!("the referee could not referee: {e}"),
    }
}

/// [`assert_conforms`] as a macro: `assert_conforms!(referee, engine)`, or
/// `assert_conforms!("case", engine)` for a shipped case.
///
/// ```
/// use semdyn::testing::Closures;
/// let mut mine = Closures::new("planar2 gravity").with_gravity(|q| {
///     let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
///     vec![-9.81 * (1.25 * c1 + 0.3 * c12), -9.81 * 0.3 * c12]
/// });
/// semdyn::assert_conforms!("synthetic_planar2", mine);
/// ```
#[macro_export]
macro_rules! assert_conforms {
    ($case:literal, $engine:expr) => {
        match $crate::testing::Referee::case($case) {
            Ok(r) => $crate::testing::assert_conforms(&r, &mut $engine),
            Err(e) => panic!("the referee could not referee: {e}"),
        }
    };
    ($referee:expr, $engine:expr) => {
        $crate::testing::assert_conforms(&$referee, &mut $engine)
    };
}
