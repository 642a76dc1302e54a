//! A whole identification: a record and a prior model in, the identified model, its
//! base parameters, their physical consistency, warnings about the excitation and the
//! scores on held-out data out. What `semdyn identify` runs and reports.
//!
//! The steps: [`Samples`] of the record (filtered, reversals left out), the [`Stack`]
//! of the prior's regressor with the asked-for friction and armature columns, the
//! [`fit`] by the chosen method, the result written into the prior
//! ([`with_parameters`]), scored on the training data and on a held-out record
//! against the prior (and the truth, when it is known: the emulated arm), and the
//! identified model diagnosed against the prior ([`diagnose()`]).
//!
//! **Warnings.** The stack's numerical rank is compared with the *structural* rank
//! (the base of the same columns on random independent states, Gautier 1991): fewer
//! means the excitation leaves base parameters the model has unidentified. A
//! condition number of the scaled base columns above [`Options::condition_limit`]
//! means the identified ones are sensitive to noise and model error. A non-physical
//! body is reported for the methods that do not enforce consistency.
//!
//! **Noise floor.** The current reading's noise, uniform whole mA in `±n` (the
//! emulated arm's default `n` = 3: standard deviation `√(((2n+1)² − 1)/12)` = 2 mA),
//! times each joint's `kt·N`: the broadband RMS no model can beat.

use nalgebra::DVector;
use serde_json::{Value, json};

use super::base::Base;
use super::estimate::{Fit, FitError, FitOptions, Method, fit};
use super::physical::{BodyParameters, Consistency};
use super::record::Record;
use super::samples::{SampleError, SampleOptions, Samples};
use super::stack::{FrictionTerms, Parameter, Stack, Terms};
use super::update::{UpdateError, Updated, with_parameters};
use super::validate::{JointScore, score};
use crate::diagnose::{self, Diagnosis, Reference, diagnose};
use crate::dynamics::StateError;
use crate::dynamics::check::Sampler;
use crate::dynamics::regressor::{PARAMETERS_PER_BODY, parameters as body_parameters};
use crate::model::{DynamicsView, Model};
use crate::report::plot::{Chart, Line};
use crate::youbot::JOINT_COUNT;
use crate::youbot::units::JointDrive;

/// How to identify.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// How samples are taken from the records.
    pub samples: SampleOptions,
    /// The terms beyond the rigid bodies.
    pub terms: Terms,
    /// The estimator.
    pub fit: FitOptions,
    /// Above this condition number of the scaled base columns, a warning.
    pub condition_limit: f64,
    /// The current reading's noise, ± whole mA (see the [module docs](self)).
    pub current_noise_ma: f64,
    /// Whether to diagnose the identified model against the prior.
    pub diagnose: bool,
}

impl Default for Options {
    /// Default samples, Coulomb and viscous friction and an armature per joint, OLS,
    /// a condition limit of 1000, ±3 mA of current noise, with the diagnosis.
    fn default() -> Self {
        Options {
            samples: SampleOptions::default(),
            terms: Terms {
                friction: FrictionTerms::CoulombViscous,
                armature: true,
            },
            fit: FitOptions::default(),
            condition_limit: 1000.0,
            current_noise_ma: 3.0,
            diagnose: true,
        }
    }
}

/// The terms the model formats cannot hold, per joint coordinate, for a parameter
/// vector ([`parameter_vector`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Extras {
    /// Coulomb torque \[N·m\].
    pub coulomb: Vec<f64>,
    /// Viscous coefficient \[N·m·s/rad\].
    pub viscous: Vec<f64>,
    /// Armature \[kg·m²\].
    pub armature: Vec<f64>,
}

impl Extras {
    /// What `model` says: its joints' `friction` and `damping`, no armature.
    #[must_use]
    pub fn of_model(model: &Model) -> Extras {
        let dynamics: Vec<_> = model.movable_joints().map(|j| j.dynamics).collect();
        Extras {
            coulomb: dynamics
                .iter()
                .map(|d| d.map_or(0.0, |d| d.friction))
                .collect(),
            viscous: dynamics
                .iter()
                .map(|d| d.map_or(0.0, |d| d.damping))
                .collect(),
            armature: vec![0.0; dynamics.len()],
        }
    }
}

/// The full parameter vector of `model` with `extras`, for the columns of `terms`.
#[must_use]
pub fn parameter_vector(model: &Model, terms: &Terms, extras: &Extras) -> DVector<f64> {
    let view = DynamicsView::new(model);
    let rigid = body_parameters(&view);
    let columns = terms.parameters(&view);
    let mut pi = DVector::zeros(columns.len());
    pi.rows_mut(0, rigid.len()).copy_from(&rigid);
    let at = |v: &[f64], j: usize| v.get(j).copied().unwrap_or(0.0);
    for (k, p) in columns.iter().enumerate() {
        match *p {
            Parameter::Body { .. } => {}
            Parameter::Coulomb { joint } => pi[k] = at(&extras.coulomb, joint),
            Parameter::Viscous { joint } => pi[k] = at(&extras.viscous, joint),
            Parameter::Armature { joint } => pi[k] = at(&extras.armature, joint),
        }
    }
    pi
}

/// Why an identification could not run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IdentifyError {
    /// The prior is not a model of the arm's five joints.
    #[error("the prior has {0} degrees of freedom; a record has the arm's five")]
    Dof(usize),
    /// The samples (of the `which` record) could not be taken.
    #[error("the {which} record: {source}")]
    Samples {
        /// `data` or `holdout`.
        which: &'static str,
        /// Why.
        source: SampleError,
    },
    /// The regressor refused a sample.
    #[error("the regressor: {0}")]
    State(#[from] StateError),
    /// The fit failed.
    #[error(transparent)]
    Fit(#[from] FitError),
    /// The parameters could not be written into the prior.
    #[error(transparent)]
    Update(#[from] UpdateError),
    /// The diagnosis against the prior failed.
    #[error("diagnosing the identified model against the prior: {0}")]
    Diagnose(#[from] diagnose::DiagnoseError),
}

/// A warning about the data or the result.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Warning {
    /// The excitation identifies fewer base parameters than the model has.
    Rank {
        /// Identified by the data.
        data: usize,
        /// The model's.
        structural: usize,
    },
    /// The scaled base columns are ill-conditioned.
    Condition {
        /// The condition number.
        condition: f64,
        /// The limit.
        limit: f64,
    },
    /// A body of the result is not physical.
    NotPhysical {
        /// The body's link.
        body: String,
        /// Its consistency.
        consistency: Consistency,
    },
    /// Fewer rows than ten per identified parameter.
    FewRows {
        /// The rows.
        rows: usize,
        /// The base parameters.
        rank: usize,
    },
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::Rank { data, structural } => write!(
                f,
                "the excitation identifies {data} of the model's {structural} base parameters: the others keep the prior's values"
            ),
            Warning::Condition { condition, limit } => write!(
                f,
                "the excitation's condition number {condition:.0} is above {limit:.0}: the estimates are sensitive to noise and model error; excite more, or ask for fewer parameters"
            ),
            Warning::NotPhysical { body, consistency } => write!(
                f,
                "{body} is not physical (mass {:.4} kg, smallest pseudo-inertia eigenvalue {:.3e}, triangle margin {:.3e}): use --method physical",
                consistency.mass, consistency.pseudo, consistency.triangle
            ),
            Warning::FewRows { rows, rank } => write!(
                f,
                "only {rows} rows for {rank} base parameters: a longer record"
            ),
        }
    }
}

/// The scores of the identified model, the prior and the truth on one record.
#[derive(Clone, Debug, PartialEq)]
pub struct Scores {
    /// The identified model's.
    pub identified: Vec<JointScore>,
    /// The prior's.
    pub prior: Vec<JointScore>,
    /// The truth's, when known.
    pub truth: Option<Vec<JointScore>>,
    /// The record's time at each sample, and per joint the filtered torque and the
    /// predictions (the plots).
    pub series: Series,
}

/// Time series of one record for the plots.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Series {
    /// Time \[s\].
    pub t: Vec<f64>,
    /// Per joint: the measured (filtered) torque.
    pub measured: Vec<Vec<f64>>,
    /// Per joint: the identified model's prediction.
    pub predicted: Vec<Vec<f64>>,
    /// Per joint: the prior's prediction.
    pub prior: Vec<Vec<f64>>,
}

/// One body's consistency.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyReport {
    /// The body's link.
    pub name: String,
    /// The identified parameters'.
    pub identified: Consistency,
    /// Plain least squares' on the same data (to compare; the same when the method is
    /// OLS).
    pub ols: Consistency,
}

/// A whole identification (see the [module docs](self)).
#[derive(Clone, Debug)]
pub struct Identification {
    /// The method.
    pub method: Method,
    /// The stack's parameters.
    pub parameters: Vec<Parameter>,
    /// The prior's parameter vector.
    pub prior: DVector<f64>,
    /// The truth's, when known.
    pub truth: Option<DVector<f64>>,
    /// The fit.
    pub fit: Fit,
    /// The structural rank.
    pub structural_rank: usize,
    /// The rows fitted and the samples they came from.
    pub rows: usize,
    /// The samples.
    pub samples: usize,
    /// The cut-off \[Hz\] and the desired angles' band \[Hz\].
    pub cutoff: f64,
    /// The band.
    pub band: f64,
    /// Each moving body's consistency.
    pub bodies: Vec<BodyReport>,
    /// The warnings.
    pub warnings: Vec<Warning>,
    /// The scores on the training record.
    pub training: Scores,
    /// The scores on the held-out record.
    pub holdout: Option<Scores>,
    /// Each joint's current-noise floor \[N·m\].
    pub floor: Vec<f64>,
    /// The identified model.
    pub updated: Updated,
    /// The identified model diagnosed against the prior.
    pub diagnosis: Option<Diagnosis>,
}

/// One base parameter in a report.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseRow {
    /// The combination in words.
    pub description: String,
    /// Its unit (the independent parameter's).
    pub unit: &'static str,
    /// Identified.
    pub identified: f64,
    /// The prior's.
    pub prior: f64,
    /// The truth's.
    pub truth: Option<f64>,
    /// Relative standard deviation.
    pub relative_deviation: f64,
    /// The RMS of its term over the rows, relative to the torque's RMS (the truth's
    /// value when known, else the identified).
    pub effect: f64,
}

impl Identification {
    /// Identifies `prior`'s parameters from `data` (see the [module docs](self));
    /// `holdout` is scored, not fitted; `truth` (a model and its extras) is scored and
    /// compared with when given.
    ///
    /// # Errors
    /// [`IdentifyError`] for a prior that is not the arm's, records that give no
    /// samples, or a fit that fails.
    pub fn run(
        prior_model: &Model,
        data: &Record,
        holdout: Option<&Record>,
        truth: Option<(&Model, &Extras)>,
        options: &Options,
    ) -> Result<Identification, IdentifyError> {
        let view = DynamicsView::new(prior_model);
        if view.dof() != JOINT_COUNT {
            return Err(IdentifyError::Dof(view.dof()));
        }
        let terms = options.terms;
        let parameters = terms.parameters(&view);
        let prior = parameter_vector(prior_model, &terms, &Extras::of_model(prior_model));
        let truth = truth.map(|(m, e)| parameter_vector(m, &terms, e));
        let samples =
            Samples::of(data, &options.samples).map_err(|source| IdentifyError::Samples {
                which: "data",
                source,
            })?;
        let stack = terms.stack(&view, &samples)?;
        let chosen = fit(&stack, &parameters, &prior, &options.fit)?;
        let ols = if options.fit.method == Method::Ols {
            chosen.clone()
        } else {
            fit(
                &stack,
                &parameters,
                &prior,
                &FitOptions {
                    method: Method::Ols,
                    ..options.fit
                },
            )?
        };
        let structural_rank = structural_base(&view, &terms)?.rank();
        let body_of = |pi: &DVector<f64>, b: usize| -> BodyParameters {
            core::array::from_fn(|k| pi[PARAMETERS_PER_BODY * b + k])
        };
        let bodies: Vec<BodyReport> = view
            .bodies()
            .iter()
            .skip(1)
            .enumerate()
            .map(|(b, body)| BodyReport {
                name: body.name.clone(),
                identified: Consistency::of(&body_of(&chosen.pi, b)),
                ols: Consistency::of(&body_of(&ols.pi, b)),
            })
            .collect();
        let mut warnings = Vec::new();
        if chosen.base.rank() < structural_rank {
            warnings.push(Warning::Rank {
                data: chosen.base.rank(),
                structural: structural_rank,
            });
        }
        if chosen.condition.is_nan() || chosen.condition > options.condition_limit {
            warnings.push(Warning::Condition {
                condition: chosen.condition,
                limit: options.condition_limit,
            });
        }
        if stack.w.nrows() < 10 * chosen.base.rank() {
            warnings.push(Warning::FewRows {
                rows: stack.w.nrows(),
                rank: chosen.base.rank(),
            });
        }
        for b in &bodies {
            if !b.identified.is_physical() {
                warnings.push(Warning::NotPhysical {
                    body: b.name.clone(),
                    consistency: b.identified,
                });
            }
        }
        let scores =
            |stack: &Stack, samples: &Samples, record: &Record| -> Result<Scores, StateError> {
                Ok(Scores {
                    identified: score(stack, samples, &chosen.pi, JOINT_COUNT),
                    prior: score(stack, samples, &prior, JOINT_COUNT),
                    truth: truth
                        .as_ref()
                        .map(|t| score(stack, samples, t, JOINT_COUNT)),
                    series: series(&view, &terms, samples, record, &chosen.pi, &prior)?,
                })
            };
        let training = scores(&stack, &samples, data)?;
        let holdout = match holdout {
            Some(record) => {
                let options = SampleOptions {
                    cutoff: Some(samples.cutoff),
                    ..options.samples.clone()
                };
                let s = Samples::of(record, &options).map_err(|source| IdentifyError::Samples {
                    which: "holdout",
                    source,
                })?;
                let st = terms.stack(&view, &s)?;
                Some(scores(&st, &s, record)?)
            }
            None => None,
        };
        let sigma_ma = {
            let n = options.current_noise_ma.max(0.0).round();
            (((2.0 * n + 1.0).powi(2) - 1.0) / 12.0).sqrt()
        };
        let floor = JointDrive::ARM
            .iter()
            .map(|d| d.amps_to_torque(sigma_ma * 1e-3).abs())
            .collect();
        let updated = with_parameters(prior_model, &parameters, &chosen.pi)?;
        let diagnosis = if options.diagnose {
            Some(diagnose(
                &updated.model,
                &Reference::Model(prior_model.clone()),
                &diagnose::Options::default(),
            )?)
        } else {
            None
        };
        Ok(Identification {
            method: options.fit.method,
            parameters,
            prior,
            truth,
            fit: chosen,
            structural_rank,
            rows: stack.w.nrows(),
            samples: samples.len(),
            cutoff: samples.cutoff,
            band: samples.band,
            bodies,
            warnings,
            training,
            holdout,
            floor,
            updated,
            diagnosis,
        })
    }

    /// The base parameters: the combination, identified, prior, truth, deviation and
    /// effect, in the base's order.
    #[must_use]
    pub fn base_rows(&self) -> Vec<BaseRow> {
        let names: Vec<String> = self.parameters.iter().map(Parameter::name).collect();
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let words = self.fit.base.describe(&refs);
        let prior = self.fit.base.reduce(&self.prior);
        let truth = self.truth.as_ref().map(|t| self.fit.base.reduce(t));
        (0..self.fit.base.rank())
            .map(|i| {
                let k = self.fit.base.independent[i];
                let reference = truth.as_ref().map_or(self.fit.base_values[i], |t| t[i]);
                BaseRow {
                    description: words[i].clone(),
                    unit: self.parameters[k].unit(),
                    identified: self.fit.base_values[i],
                    prior: prior[i],
                    truth: truth.as_ref().map(|t| t[i]),
                    relative_deviation: self.fit.relative_deviation[i],
                    effect: self.fit.column_effect[i] * reference.abs(),
                }
            })
            .collect()
    }

    /// The plots: per joint, the held-out (or training) record's measured and
    /// predicted torque, as `(file stem, SVG)`.
    #[must_use]
    pub fn plots(&self) -> Vec<(String, String)> {
        let (scores, which) = match &self.holdout {
            Some(h) => (h, "held-out"),
            None => (&self.training, "training"),
        };
        let s = &scores.series;
        (0..JOINT_COUNT)
            .map(|j| {
                let chart = Chart {
                    title: format!("J{}: torque on the {which} record (N·m)", j + 1),
                    x: s.t.clone(),
                    x_label: "t (s)".into(),
                    lines: vec![
                        Line::new("measured (filtered)", "black", s.measured[j].clone()),
                        Line::new("identified", "blue", s.predicted[j].clone()),
                        Line::new("prior", "#c0392b", s.prior[j].clone()),
                    ],
                    symmetric: false,
                };
                (format!("J{}-torque", j + 1), chart.svg())
            })
            .collect()
    }

    /// The report in Markdown, `plots` the plot files' paths relative to it.
    #[must_use]
    pub fn markdown(&self, title: &str, plots: Option<&[String]>) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(s, "# {title}\n");
        let _ = writeln!(
            s,
            "Method **{}**; {} rows from {} samples; low-pass cut-off {:.2} Hz (the desired angles' band ends at {:.2} Hz); {} base parameters identified of the model's {}; condition number of the scaled base columns {:.1}.\n",
            method_name(self.method),
            self.rows,
            self.samples,
            self.cutoff,
            self.band,
            self.fit.base.rank(),
            self.structural_rank,
            self.fit.condition
        );
        if self.warnings.is_empty() {
            let _ = writeln!(s, "No warnings.\n");
        } else {
            let _ = writeln!(s, "Warnings:\n");
            for w in &self.warnings {
                let _ = writeln!(s, "- {w}");
            }
            s.push('\n');
        }
        let _ = writeln!(s, "## Torque prediction (RMS, N·m)\n");
        let _ = writeln!(
            s,
            "In the band: against the filtered motor torque the fit reads. Broadband: against the torque as read from the currents, which no model can predict better than the current noise floor (and the drive's current above the band, which the truth's broadband column shows).\n"
        );
        let mut table = |name: &str, sc: &Scores| {
            let _ = writeln!(s, "### {name}\n");
            let truth = sc.truth.is_some();
            let _ = writeln!(
                s,
                "| joint | rows | identified | prior |{} identified (broadband) | prior (broadband) |{} noise floor |",
                if truth { " truth |" } else { "" },
                if truth { " truth (broadband) |" } else { "" }
            );
            let _ = writeln!(
                s,
                "|---|---|---|---|{}---|---|{}---|",
                if truth { "---|" } else { "" },
                if truth { "---|" } else { "" }
            );
            for j in 0..JOINT_COUNT {
                let t = sc.truth.as_ref().map(|t| t[j]);
                let _ = writeln!(
                    s,
                    "| J{} | {} | {:.4} | {:.4} |{} {:.4} | {:.4} |{} {:.4} |",
                    j + 1,
                    sc.identified[j].rows,
                    sc.identified[j].band,
                    sc.prior[j].band,
                    t.map_or(String::new(), |t| format!(" {:.4} |", t.band)),
                    sc.identified[j].broadband,
                    sc.prior[j].broadband,
                    t.map_or(String::new(), |t| format!(" {:.4} |", t.broadband)),
                    self.floor[j]
                );
            }
            s.push('\n');
        };
        if let Some(h) = &self.holdout {
            table("Held-out record", h);
        }
        table("Training record", &self.training);
        if let Some(plots) = plots {
            for p in plots {
                let _ = writeln!(s, "![{p}]({p})");
            }
            s.push('\n');
        }
        let _ = writeln!(s, "## Base parameters\n");
        let _ = writeln!(
            s,
            "Each base parameter is one independent parameter plus the dependent ones it absorbs (QR with column pivoting of the scaled regressor). σ/|π|: relative standard deviation; effect: the RMS of the parameter's term relative to the torque's RMS.\n"
        );
        let truth = self.truth.is_some();
        let _ = writeln!(
            s,
            "| base parameter | unit | identified | prior |{} σ/\\|π\\| | effect |",
            if truth { " truth | error |" } else { "" }
        );
        let _ = writeln!(
            s,
            "|---|---|---|---|{}---|---|",
            if truth { "---|---|" } else { "" }
        );
        for r in self.base_rows() {
            let t = r.truth.map_or(String::new(), |t| {
                format!(" {} | {} |", num(t), relative(r.identified, t))
            });
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |{} {:.2e} | {:.2e} |",
                r.description,
                r.unit,
                num(r.identified),
                num(r.prior),
                t,
                r.relative_deviation,
                r.effect
            );
        }
        s.push('\n');
        let _ = writeln!(s, "## Physical consistency\n");
        let _ = writeln!(
            s,
            "A body is physical when its pseudo-inertia is positive definite (positive mass, positive principal moments, the triangle inequality). Plain least squares on the same data beside the chosen method.\n"
        );
        let _ = writeln!(
            s,
            "| body | mass (kg) | smallest pseudo-inertia eigenvalue | triangle margin | physical | OLS: mass | OLS: eigenvalue | OLS: triangle | OLS: physical |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
        for b in &self.bodies {
            let yes = |c: &Consistency| if c.is_physical() { "yes" } else { "**no**" };
            let _ = writeln!(
                s,
                "| {} | {:.4} | {:.3e} | {:.3e} | {} | {:.4} | {:.3e} | {:.3e} | {} |",
                b.name,
                b.identified.mass,
                b.identified.pseudo,
                b.identified.triangle,
                yes(&b.identified),
                b.ols.mass,
                b.ols.pseudo,
                b.ols.triangle,
                yes(&b.ols)
            );
        }
        s.push('\n');
        let _ = writeln!(s, "## What changed from the prior\n");
        let _ = writeln!(
            s,
            "Each moving body's mass and centre of mass (in its own frame) in the prior and in the identified model. A body's own mass is identified only as far as the base parameters above separate it; the rest is the fit's choice near the prior.\n"
        );
        let _ = writeln!(
            s,
            "| body | prior mass (kg) | identified mass (kg) | change | prior CoM (m) | identified CoM (m) | moved (mm) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        let com = |pi: &DVector<f64>, b: usize| -> [f64; 3] {
            let m = pi[PARAMETERS_PER_BODY * b];
            core::array::from_fn(|k| {
                if m > 0.0 {
                    pi[PARAMETERS_PER_BODY * b + 1 + k] / m
                } else {
                    0.0
                }
            })
        };
        for (b, body) in self.bodies.iter().enumerate() {
            let (m0, m1) = (
                self.prior[PARAMETERS_PER_BODY * b],
                self.fit.pi[PARAMETERS_PER_BODY * b],
            );
            let (c0, c1) = (com(&self.prior, b), com(&self.fit.pi, b));
            let moved = (0..3).map(|k| (c1[k] - c0[k]).powi(2)).sum::<f64>().sqrt();
            let v = |c: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", c[0], c[1], c[2]);
            let _ = writeln!(
                s,
                "| {} | {:.4} | {:.4} | {} | {} | {} | {:.1} |",
                body.name,
                m0,
                m1,
                relative(m1, m0),
                v(c0),
                v(c1),
                1e3 * moved
            );
        }
        s.push('\n');
        let extras: Vec<(usize, &Parameter)> = self
            .parameters
            .iter()
            .enumerate()
            .filter(|(_, p)| !matches!(p, Parameter::Body { .. }))
            .collect();
        if !extras.is_empty() {
            let _ = writeln!(s, "## Friction and armature\n");
            let _ = writeln!(
                s,
                "| parameter | unit | identified |{}",
                if truth { " truth | error |" } else { "" }
            );
            let _ = writeln!(s, "|---|---|---|{}", if truth { "---|---|" } else { "" });
            for (k, p) in extras {
                let v = self.fit.pi[k];
                let t = self.truth.as_ref().map_or(String::new(), |t| {
                    format!(" {} | {} |", num(t[k]), relative(v, t[k]))
                });
                let _ = writeln!(s, "| {} | {} | {} |{}", p.name(), p.unit(), num(v), t);
            }
            let _ = writeln!(
                s,
                "\nThe armature of a joint whose axis no other body's inertia distinguishes from its link's (J1, vertical) is part of a base parameter (above), not identified alone.\n"
            );
        }
        if let Some(d) = &self.diagnosis {
            let text = crate::report::diagnosis::markdown(
                d,
                "The identified model against the prior",
                None,
            );
            // One level down: the diagnosis is a section of this report.
            for line in text.lines() {
                if line.starts_with('#') {
                    let _ = writeln!(s, "#{line}");
                } else {
                    let _ = writeln!(s, "{line}");
                }
            }
        }
        s
    }

    /// The result as JSON.
    #[must_use]
    pub fn json(&self) -> Value {
        let scores = |sc: &Scores| {
            let rows = |v: &[JointScore]| -> Vec<Value> {
                v.iter()
                    .map(|s| json!({"band": s.band, "broadband": s.broadband, "rows": s.rows}))
                    .collect()
            };
            json!({
                "identified": rows(&sc.identified),
                "prior": rows(&sc.prior),
                "truth": sc.truth.as_ref().map(|t| rows(t)),
            })
        };
        let body = |c: &Consistency| json!({"mass": c.mass, "pseudo_min_eigenvalue": c.pseudo, "triangle": c.triangle, "physical": c.is_physical()});
        json!({
            "method": method_name(self.method),
            "rows": self.rows,
            "samples": self.samples,
            "cutoff_hz": self.cutoff,
            "band_hz": self.band,
            "rank": self.fit.base.rank(),
            "structural_rank": self.structural_rank,
            "condition": self.fit.condition,
            "warnings": self.warnings.iter().map(ToString::to_string).collect::<Vec<_>>(),
            "base": self.base_rows().iter().map(|r| json!({
                "description": r.description, "unit": r.unit, "identified": r.identified,
                "prior": r.prior, "truth": r.truth, "relative_deviation": r.relative_deviation,
                "effect": r.effect,
            })).collect::<Vec<_>>(),
            "parameters": self.parameters.iter().zip(self.fit.pi.iter()).map(|(p, v)| json!({
                "name": p.name(), "unit": p.unit(), "value": v,
            })).collect::<Vec<_>>(),
            "bodies": self.bodies.iter().map(|b| json!({
                "name": b.name, "identified": body(&b.identified), "ols": body(&b.ols),
            })).collect::<Vec<_>>(),
            "training": scores(&self.training),
            "holdout": self.holdout.as_ref().map(scores),
            "noise_floor": self.floor,
            "armature": self.updated.armature,
            "diagnosis": self.diagnosis.as_ref().map(crate::report::diagnosis::json),
        })
    }
}

/// The method's name on the command line.
#[must_use]
pub fn method_name(method: Method) -> &'static str {
    match method {
        Method::Ols => "ols",
        Method::Wls => "wls",
        Method::Ridge => "ridge",
        Method::Physical => "physical",
    }
}

/// `x` to five significant digits (below 10⁻¹², rounding: 0).
fn num(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0".into()
    } else if x.abs() >= 1e-3 && x.abs() < 1e4 {
        let digits = (4 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.4e}")
    }
}

/// `(a − b)/|b|` in per cent, or the difference when `b` is zero.
fn relative(a: f64, b: f64) -> String {
    if b.abs() > 1e-12 {
        format!("{:+.3} %", 100.0 * (a - b) / b.abs())
    } else {
        format!("{:+.2e}", a - b)
    }
}

/// The base of `terms`' columns on random independent states (see the
/// [module docs](self)).
fn structural_base(view: &DynamicsView, terms: &Terms) -> Result<Base, StateError> {
    let dof = view.dof();
    let states = 40;
    let columns = terms.parameters(view).len();
    let mut w = nalgebra::DMatrix::zeros(states * dof, columns);
    let mut sampler = Sampler::new(0x9E37_79B9_7F4A_7C15);
    for s in 0..states {
        let q: Vec<f64> = (0..dof).map(|_| sampler.uniform(-3.0, 3.0)).collect();
        let qd: Vec<f64> = (0..dof).map(|_| sampler.uniform(-1.0, 1.0)).collect();
        let qdd: Vec<f64> = (0..dof).map(|_| sampler.uniform(-1.0, 1.0)).collect();
        let sign: Vec<f64> = qd.iter().map(|v| super::samples::sign(*v)).collect();
        let block = terms.block(view, &q, &qd, &qdd, &sign)?;
        w.rows_mut(s * dof, dof).copy_from(&block);
    }
    let d = super::estimate::scales(&w, &terms.parameters(view));
    for (k, mut c) in w.column_iter_mut().enumerate() {
        c /= d[k];
    }
    Ok(Base::of(&w, 1e-8))
}

/// The plot series of one record: every sample, the rows left out included.
fn series(
    view: &DynamicsView,
    terms: &Terms,
    samples: &Samples,
    record: &Record,
    pi: &DVector<f64>,
    prior: &DVector<f64>,
) -> Result<Series, StateError> {
    let n = samples.len();
    let mut out = Series {
        t: samples.rows.iter().map(|&r| record.t[r]).collect(),
        measured: vec![vec![0.0; n]; JOINT_COUNT],
        predicted: vec![vec![0.0; n]; JOINT_COUNT],
        prior: vec![vec![0.0; n]; JOINT_COUNT],
    };
    for k in 0..n {
        let block = terms.sample_block(view, samples, k)?;
        let (p, b) = (&block * pi, &block * prior);
        for j in 0..JOINT_COUNT {
            out.measured[j][k] = samples.tau[k][j];
            out.predicted[j][k] = p[j];
            out.prior[j][k] = b[j];
        }
    }
    Ok(out)
}
