//! What a model predicts for the reference's states, stacked into one vector in the
//! reference's order: per state, τ (when the reference has it), then g, then M
//! row-major.
//!
//! Two paths: the runtime engine on the edited model (any edit), and, for edits of
//! inertial parameters alone, the regressor stack `Y·π` of the unedited kinematics
//! (torques are linear in the ten parameters of each body: Atkeson, An & Hollerbach,
//! *Estimation of inertial parameters of manipulator loads and links*, IJRR 5(3),
//! 1986), which costs one matrix-vector product per hypothesis.

use nalgebra::{DMatrix, DVector};

use crate::dynamics::{JointSlice, StateError, TypedEngine, regressor};
use crate::formats::table::StateTable;
use crate::model::{DynamicsView, Model};

/// Which quantities the reference gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Quantities {
    /// Inverse-dynamics torques.
    pub tau: bool,
    /// Gravity torques.
    pub g: bool,
    /// The mass matrix.
    pub m: bool,
}

impl Quantities {
    /// The quantities every row of `table` gives (a quantity some rows lack is not
    /// used).
    pub fn of(table: &StateTable) -> Quantities {
        let all = |f: fn(&crate::formats::table::StateRow) -> bool| table.rows.iter().all(f);
        Quantities {
            tau: all(|r| r.tau.is_some()),
            g: all(|r| r.g.is_some()),
            m: all(|r| r.m.is_some()),
        }
    }

    /// Entries per state for `n` coordinates.
    pub fn per_state(&self, n: usize) -> usize {
        n * (self.tau as usize + self.g as usize) + if self.m { n * n } else { 0 }
    }

    /// The names of the quantities given.
    pub fn names(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        if self.tau {
            v.push("tau");
        }
        if self.g {
            v.push("g");
        }
        if self.m {
            v.push("M");
        }
        v
    }
}

/// The reference stacked, with the joint each entry belongs to.
#[derive(Clone, Debug)]
pub struct Stack {
    /// The reference's numbers.
    pub values: Vec<f64>,
    /// The coordinate of each entry (an `M` entry: its row).
    pub joint: Vec<usize>,
    /// The state of each entry.
    pub state: Vec<usize>,
}

impl Stack {
    /// `table` stacked for `quantities`.
    pub fn new(table: &StateTable, quantities: Quantities) -> Stack {
        let n = table.joints.len();
        let mut s = Stack {
            values: Vec::new(),
            joint: Vec::new(),
            state: Vec::new(),
        };
        for (k, r) in table.rows.iter().enumerate() {
            let mut push = |v: &[f64], row: &dyn Fn(usize) -> usize| {
                for (i, x) in v.iter().enumerate() {
                    s.values.push(*x);
                    s.joint.push(row(i));
                    s.state.push(k);
                }
            };
            if quantities.tau {
                push(r.tau.as_deref().unwrap_or_default(), &|i| i);
            }
            if quantities.g {
                push(r.g.as_deref().unwrap_or_default(), &|i| i);
            }
            if quantities.m {
                push(r.m.as_deref().unwrap_or_default(), &|i| i / n);
            }
        }
        s
    }
}

/// Predicts the stack for edited models of one base.
#[derive(Clone, Debug)]
pub struct Predictor {
    states: StateTable,
    quantities: Quantities,
    /// The regressor stack of the base kinematics.
    y: DMatrix<f64>,
}

impl Predictor {
    /// The predictor for `base` with its states shifted by `shift` (per coordinate).
    ///
    /// # Errors
    /// [`StateError`] when a state does not fit the model.
    pub fn new(
        base: &Model,
        shift: &[f64],
        states: &StateTable,
        quantities: Quantities,
    ) -> Result<Predictor, StateError> {
        let view = DynamicsView::new(base);
        let n = view.dof();
        let cols = regressor::PARAMETERS_PER_BODY * view.joint_count();
        let per = quantities.per_state(n);
        let mut y = DMatrix::zeros(per * states.rows.len(), cols);
        let zero = vec![0.0; n];
        let mut row = 0;
        let shifted = shifted(states, shift);
        for r in &shifted.rows {
            let gravity = if quantities.g || quantities.m {
                Some(regressor::regressor(&view, &r.q, &zero, &zero)?)
            } else {
                None
            };
            if quantities.tau {
                let yt = regressor::regressor(&view, &r.q, &r.qd, &r.qdd)?;
                y.rows_mut(row, n).copy_from(&yt);
                row += n;
            }
            if let (true, Some(yg)) = (quantities.g, &gravity) {
                y.rows_mut(row, n).copy_from(yg);
                row += n;
            }
            if let (true, Some(yg)) = (quantities.m, &gravity) {
                // Column k of M: τ(q, 0, e_k) − g(q).
                let mut e = vec![0.0; n];
                let mut block = DMatrix::zeros(n * n, cols);
                for k in 0..n {
                    e[k] = 1.0;
                    let yk = regressor::regressor(&view, &r.q, &zero, &e)? - yg;
                    for a in 0..n {
                        block.row_mut(a * n + k).copy_from(&yk.row(a));
                    }
                    e[k] = 0.0;
                }
                y.rows_mut(row, n * n).copy_from(&block);
                row += n * n;
            }
        }
        Ok(Predictor {
            states: shifted,
            quantities,
            y,
        })
    }

    /// The prediction of `model`, whose kinematics are the base's (only inertial
    /// parameters edited): `Y·π`.
    pub fn inertial(&self, model: &Model) -> Vec<f64> {
        let pi: DVector<f64> = regressor::parameters(&DynamicsView::new(model));
        (&self.y * pi).as_slice().to_vec()
    }

    /// The prediction of any `model` at the base's states shifted by `shift` more,
    /// by the runtime engine.
    ///
    /// # Errors
    /// [`StateError`] when a state does not fit the model.
    pub fn full(&self, model: &Model, shift: &[f64]) -> Result<Vec<f64>, StateError> {
        predict(model, &shifted(&self.states, shift), self.quantities)
    }
}

/// `states` with every `q` shifted by `shift`.
pub fn shifted(states: &StateTable, shift: &[f64]) -> StateTable {
    let mut t = states.clone();
    if shift.iter().any(|s| *s != 0.0) {
        for r in &mut t.rows {
            for (q, s) in r.q.iter_mut().zip(shift) {
                *q += s;
            }
        }
    }
    t
}

/// The stack of `quantities` that `model` gives at `states`, by the runtime engine.
///
/// # Errors
/// [`StateError`] when a state does not fit the model.
pub fn predict(
    model: &Model,
    states: &StateTable,
    quantities: Quantities,
) -> Result<Vec<f64>, StateError> {
    let engine = TypedEngine::new(model);
    let mut ws = engine.workspace();
    let n = engine.view().dof();
    let mut out = Vec::with_capacity(quantities.per_state(n) * states.rows.len());
    for r in &states.rows {
        let q = JointSlice::positions(&r.q);
        if quantities.tau {
            let t = engine.inverse_dynamics_in(
                &mut ws,
                q,
                JointSlice::velocities(&r.qd),
                JointSlice::accelerations(&r.qdd),
            )?;
            out.extend_from_slice(t.as_slice());
        }
        if quantities.g {
            out.extend_from_slice(engine.gravity_in(&mut ws, q)?.as_slice());
        }
        if quantities.m {
            let m = engine.mass_matrix_in(&mut ws, q)?;
            for a in 0..n {
                for b in 0..n {
                    out.push(m[(a, b)]);
                }
            }
        }
    }
    Ok(out)
}

/// `model`'s table at `states`: τ and g (and M when `mass_matrix`).
///
/// # Errors
/// [`StateError`] when a state does not fit the model.
pub fn table(
    model: &Model,
    states: &StateTable,
    mass_matrix: bool,
) -> Result<StateTable, StateError> {
    let q = Quantities {
        tau: true,
        g: true,
        m: mass_matrix,
    };
    let stack = predict(model, states, q)?;
    let n = states.joints.len();
    let per = q.per_state(n);
    let mut t = states.clone();
    for (k, r) in t.rows.iter_mut().enumerate() {
        let s = &stack[k * per..(k + 1) * per];
        r.tau = Some(s[..n].to_vec());
        r.g = Some(s[n..2 * n].to_vec());
        r.m = mass_matrix.then(|| s[2 * n..].to_vec());
    }
    Ok(t)
}
