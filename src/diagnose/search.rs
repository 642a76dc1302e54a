//! The search: every single hypothesis fitted and scored against the reference, then
//! pairs from a beam of the best singles, then (for a difference two mistakes do not
//! explain) a greedy walk of up to [`Options::max_causes`](super::Options) steps.

use super::catalogue::{
    Edit, Fitted, Form, Hypothesis, Parameter, Value, apply, fitted_edits, fitted_names, hypotheses,
};
use super::fit::least_squares;
use super::predict::{Predictor, Quantities};
use crate::dynamics::StateError;
use crate::formats::table::StateTable;
use crate::model::{JointKind, Model};

/// A model reached by applying hypotheses, and how it fits the reference.
#[derive(Clone, Debug)]
pub(crate) struct Candidate {
    /// The hypotheses applied, in order, with their parameters filled in.
    pub steps: Vec<Hypothesis>,
    /// The edited model.
    pub model: Model,
    /// The per-coordinate offsets of the states.
    pub shift: Vec<f64>,
    /// Prediction − reference.
    pub residual: Vec<f64>,
    /// `max |residual|`.
    pub max: f64,
}

impl Candidate {
    pub fn fitted(&self) -> usize {
        self.steps.iter().map(|h| h.fitted_parameters()).sum()
    }
}

/// One base model with its predictor.
pub(crate) struct Base<'a> {
    pub model: Model,
    pub shift: Vec<f64>,
    pub steps: Vec<Hypothesis>,
    pub predictor: Predictor,
    /// The base's own prediction.
    pub prediction: Vec<f64>,
    pub reference: &'a [f64],
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn minus(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x - y).collect()
}

impl<'a> Base<'a> {
    pub fn new(
        model: Model,
        shift: Vec<f64>,
        steps: Vec<Hypothesis>,
        states: &StateTable,
        quantities: Quantities,
        reference: &'a [f64],
    ) -> Result<Base<'a>, StateError> {
        let predictor = Predictor::new(&model, &shift, states, quantities)?;
        let prediction = predictor.full(&model, &vec![0.0; shift.len()])?;
        Ok(Base {
            model,
            shift,
            steps,
            predictor,
            prediction,
            reference,
        })
    }

    /// The base at `c`'s edited model.
    pub fn at(
        c: &Candidate,
        states: &StateTable,
        quantities: Quantities,
        reference: &'a [f64],
    ) -> Result<Base<'a>, StateError> {
        Base::new(
            c.model.clone(),
            c.shift.clone(),
            c.steps.clone(),
            states,
            quantities,
            reference,
        )
    }

    pub fn candidate(&self) -> Candidate {
        let residual = minus(&self.prediction, self.reference);
        Candidate {
            steps: self.steps.clone(),
            model: self.model.clone(),
            shift: self.shift.clone(),
            max: max_abs(&residual),
            residual,
        }
    }

    /// The prediction of the base with `edits`.
    fn predict(&self, edits: &[Edit], inertial: bool) -> Option<(Model, Vec<f64>, Vec<f64>)> {
        let mut m = self.model.clone();
        let mut extra = vec![0.0; self.shift.len()];
        apply(&mut m, &mut extra, edits);
        let p = if inertial {
            self.predictor.inertial(&m)
        } else {
            self.predictor.full(&m, &extra).ok()?
        };
        if p.iter().any(|x| !x.is_finite()) {
            return None;
        }
        Some((m, extra, p))
    }

    /// `h` on this base: its parameters fitted, its prediction and residual. `None`
    /// when it cannot be evaluated.
    pub fn evaluate(&self, h: &Hypothesis) -> Option<(Candidate, Vec<f64>)> {
        let (h, edits) = match &h.form {
            Form::Exact(e) => (h.clone(), e.clone()),
            Form::Fitted(f) => {
                let x = self.fit(*f)?;
                if !self.identified(*f, &x) {
                    return None;
                }
                let mut filled = h.clone();
                filled.parameters = fitted_names(*f)
                    .iter()
                    .zip(&x)
                    .map(|(name, v)| Parameter {
                        name,
                        value: Value::Number(*v),
                    })
                    .collect();
                if let Fitted::GravityScale = f {
                    filled.parameters.push(Parameter {
                        name: "magnitude",
                        value: Value::Number(x[0] * self.model.gravity.norm()),
                    });
                }
                (filled, fitted_edits(&self.model, *f, &x))
            }
        };
        let (model, extra, prediction) = self.predict(&edits, h.is_inertial())?;
        let residual = minus(&prediction, self.reference);
        let mut steps = self.steps.clone();
        steps.push(h);
        Some((
            Candidate {
                steps,
                model,
                shift: self.shift.iter().zip(&extra).map(|(a, b)| a + b).collect(),
                max: max_abs(&residual),
                residual,
            },
            prediction,
        ))
    }

    fn fit(&self, f: Fitted) -> Option<Vec<f64>> {
        let inertial = matches!(f, Fitted::TensorTurn { .. });
        match f {
            Fitted::GravityScale => {
                // τ is affine in the gravity scale s: p(s) = p(0) + s·G.
                let mut zero = self.model.clone();
                zero.gravity *= 0.0;
                let p0 = self
                    .predictor
                    .full(&zero, &vec![0.0; self.shift.len()])
                    .ok()?;
                let g = minus(&self.prediction, &p0);
                let gg: f64 = g.iter().map(|x| x * x).sum();
                if gg == 0.0 {
                    return None;
                }
                let gr: f64 = g
                    .iter()
                    .zip(p0.iter().zip(self.reference))
                    .map(|(gi, (a, r))| gi * (r - a))
                    .sum();
                Some(vec![gr / gg])
            }
            Fitted::Offset { joint, .. } => {
                let periodic = self.model.joint(joint).kind() != JointKind::Prismatic;
                let starts: Vec<Vec<f64>> = if periodic {
                    (0..12)
                        .map(|k| {
                            vec![-std::f64::consts::PI + k as f64 * std::f64::consts::PI / 6.0]
                        })
                        .collect()
                } else {
                    vec![vec![0.0]]
                };
                self.fit_from(f, &starts, &[1e-7], inertial)
            }
            Fitted::TensorTurn { .. } => {
                use std::f64::consts::{FRAC_PI_2, PI};
                let starts = [
                    [0.0, 0.0, 0.0],
                    [FRAC_PI_2, 0.0, 0.0],
                    [0.0, FRAC_PI_2, 0.0],
                    [0.0, 0.0, FRAC_PI_2],
                    [PI, 0.0, 0.0],
                    [0.0, PI, 0.0],
                    [0.0, 0.0, PI],
                    [0.5, 0.5, 0.5],
                ]
                .map(|s| s.to_vec());
                self.fit_from(f, &starts, &[1e-7; 3], inertial)
            }
        }
    }

    /// Whether the states determine every fitted parameter at `x`: the Jacobian of
    /// the prediction has full rank. A turn of a tensor of which the states see one
    /// moment (the first link of an arm about the vertical) fits any change of that
    /// moment, and would explain what is not a turn.
    fn identified(&self, f: Fitted, x: &[f64]) -> bool {
        let inertial = matches!(f, Fitted::TensorTurn { .. });
        let Some((_, _, p0)) = self.predict(&fitted_edits(&self.model, f, x), inertial) else {
            return false;
        };
        let k = x.len();
        let mut j = nalgebra::DMatrix::zeros(p0.len(), k);
        for c in 0..k {
            let mut xc = x.to_vec();
            xc[c] += 1e-6;
            let Some((_, _, pc)) = self.predict(&fitted_edits(&self.model, f, &xc), inertial)
            else {
                return false;
            };
            for (i, (a, b)) in pc.iter().zip(&p0).enumerate() {
                j[(i, c)] = (a - b) / 1e-6;
            }
        }
        let sv = j.singular_values();
        let (lo, hi) = (sv.min(), sv.max());
        hi > 0.0 && lo > 1e-6 * hi
    }

    /// Least squares from the three best of `starts`.
    fn fit_from(
        &self,
        f: Fitted,
        starts: &[Vec<f64>],
        steps: &[f64],
        inertial: bool,
    ) -> Option<Vec<f64>> {
        let mut residual = |x: &[f64]| -> Option<Vec<f64>> {
            let (_, _, p) = self.predict(&fitted_edits(&self.model, f, x), inertial)?;
            Some(minus(&p, self.reference))
        };
        let mut ranked: Vec<(f64, Vec<f64>)> = starts
            .iter()
            .filter_map(|s| {
                let r = residual(s)?;
                Some((r.iter().map(|x| x * x).sum(), s.clone()))
            })
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let best: Vec<Vec<f64>> = ranked.into_iter().take(3).map(|(_, s)| s).collect();
        let solution = least_squares(&mut residual, &best, steps)?;
        Some(solution.x)
    }
}

/// The result of scoring every hypothesis on one base.
pub(crate) struct Scored {
    /// Hypotheses that change the prediction, ranked by what they leave.
    pub ranked: Vec<Candidate>,
    /// Hypotheses without effect on the states.
    pub no_effect: Vec<Hypothesis>,
}

/// Scores every hypothesis of the base's model (except those already applied).
pub(crate) fn score(base: &Base<'_>, effect_floor: f64) -> Scored {
    let mut ranked = Vec::new();
    let mut no_effect = Vec::new();
    for h in hypotheses(&base.model) {
        if base
            .steps
            .iter()
            .any(|s| s.kind == h.kind && s.subject == h.subject)
        {
            continue;
        }
        let Some((c, prediction)) = base.evaluate(&h) else {
            continue;
        };
        let effect = max_abs(&minus(&prediction, &base.prediction));
        if effect <= effect_floor {
            no_effect.push(c.steps.last().cloned().unwrap_or(h));
        } else {
            ranked.push(c);
        }
    }
    ranked.sort_by(|a, b| a.max.total_cmp(&b.max));
    Scored { ranked, no_effect }
}
