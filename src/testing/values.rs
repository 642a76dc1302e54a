//! The numbers of one state on either side: the states asked about, what the code
//! under test and semdyn give for each, and their difference per quantity.

use super::boundary::Declared;
use super::engine::{Answer, NotAnswered, UserEngine};
use super::quantity::Quantity;
use super::report::{Check, OracleCheck, Problem};
use crate::dynamics::KinematicsError;
use crate::dynamics::kinematics::JacobianAxes;
use crate::dynamics::{JointSlice, TypedEngine};
use crate::model::{DynamicsView, LinkId, Model};
use crate::report::conformance::Golden;

/// One state asked about, in the model's order and units.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Probe {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    /// The torques forward dynamics is asked about.
    pub tau: Vec<f64>,
}

/// One side's numbers for one probe, in the model's order and units. `poses` and
/// `jacobians` hold one entry per link asked about: a pose as its 3×4 `[R | p]` by
/// rows, a Jacobian as 6 × dof by rows, angular rows first.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Values {
    pub tau: Option<Vec<f64>>,
    pub g: Option<Vec<f64>>,
    /// Row-major.
    pub m: Option<Vec<f64>>,
    pub c: Option<Vec<f64>>,
    pub fd: Option<Vec<f64>>,
    pub poses: Vec<Option<Vec<f64>>>,
    pub jacobians: Vec<Option<Vec<f64>>>,
}

impl Values {
    /// The entries of `quantity` (poses and Jacobians of every link in turn), `None`
    /// when not given.
    pub fn entries(&self, quantity: Quantity) -> Option<Vec<f64>> {
        let links = |v: &[Option<Vec<f64>>]| {
            if v.iter().all(Option::is_none) {
                None
            } else {
                Some(v.iter().flatten().flatten().copied().collect())
            }
        };
        match quantity {
            Quantity::InverseDynamics => self.tau.clone(),
            Quantity::Gravity => self.g.clone(),
            Quantity::MassMatrix => self.m.clone(),
            Quantity::Coriolis => self.c.clone(),
            Quantity::ForwardDynamics => self.fd.clone(),
            Quantity::Pose => links(&self.poses),
            Quantity::Jacobian => links(&self.jacobians),
        }
    }
}

/// What semdyn computes: the runtime engine of the model, and the links asked about.
pub(crate) struct Reference<'m> {
    pub model: &'m Model,
    engine: TypedEngine,
    view: DynamicsView,
    pub links: Vec<LinkId>,
}

impl<'m> Reference<'m> {
    pub fn new(model: &'m Model, links: Vec<LinkId>) -> Reference<'m> {
        Reference {
            model,
            engine: TypedEngine::new(model),
            view: DynamicsView::new(model),
            links,
        }
    }

    /// The values of `asked` at `p`, the Jacobians in `axes`.
    pub fn values(
        &self,
        p: &Probe,
        asked: &[Quantity],
        axes: JacobianAxes,
    ) -> Result<Values, KinematicsError> {
        let e = &self.engine;
        let mut ws = e.workspace();
        let q = JointSlice::positions(&p.q);
        let qd = JointSlice::velocities(&p.qd);
        let mut v = Values::default();
        for &a in asked {
            match a {
                Quantity::InverseDynamics => {
                    let t =
                        e.inverse_dynamics_in(&mut ws, q, qd, JointSlice::accelerations(&p.qdd))?;
                    v.tau = Some(t.as_slice().to_vec());
                }
                Quantity::Gravity => v.g = Some(e.gravity_in(&mut ws, q)?.as_slice().to_vec()),
                Quantity::MassMatrix => {
                    let m = e.mass_matrix_in(&mut ws, q)?;
                    v.m = Some(m.transpose().as_slice().to_vec());
                }
                Quantity::Coriolis => {
                    v.c = Some(e.coriolis_in(&mut ws, q, qd)?.as_slice().to_vec());
                }
                Quantity::ForwardDynamics => {
                    let f = e.forward_dynamics_in(&mut ws, q, qd, JointSlice::torques(&p.tau))?;
                    v.fd = Some(f.as_slice().to_vec());
                }
                Quantity::Pose => {
                    v.poses = self
                        .links
                        .iter()
                        .map(|&l| {
                            crate::model::statics::link_pose(&self.view, &p.q, l)
                                .map(|x| Some(pose_entries(&x)))
                        })
                        .collect::<Result<_, _>>()?;
                }
                Quantity::Jacobian => {
                    let mut out = Vec::with_capacity(self.links.len());
                    for &l in &self.links {
                        let name = &self.model.link(l).name;
                        let j = e.frame_jacobian_in(&mut ws, q, name, axes)?;
                        out.push(Some(j.transpose().as_slice().to_vec()));
                    }
                    v.jacobians = out;
                }
            }
        }
        Ok(v)
    }
}

/// A pose as its 3×4 `[R | p]` by rows.
pub(crate) fn pose_entries(x: &crate::semantics::PoseCoords<f64>) -> Vec<f64> {
    let r = x.rotation.matrix();
    let p = x.translation;
    let mut out = Vec::with_capacity(12);
    for i in 0..3 {
        out.extend_from_slice(&[r[(i, 0)], r[(i, 1)], r[(i, 2)], p[i]]);
    }
    out
}

/// The largest absolute difference of two entry lists and where it is; infinite
/// when the lengths differ or an entry is not finite.
pub(crate) fn largest(a: &[f64], b: &[f64]) -> (f64, usize) {
    if a.len() != b.len() {
        return (f64::INFINITY, 0);
    }
    let mut worst = (0.0, 0);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        let d = (x - y).abs();
        let d = if d.is_nan() { f64::INFINITY } else { d };
        if d > worst.0 {
            worst = (d, k);
        }
    }
    worst
}

/// The code's answers.
pub(crate) struct Asked {
    pub quantities: Vec<Quantity>,
    pub values: Vec<Values>,
    pub problems: Vec<Problem>,
}

impl Asked {
    pub fn run(
        engine: &mut dyn UserEngine,
        declared: &Declared,
        probes: &[Probe],
        model: &Model,
        links: &[LinkId],
    ) -> Asked {
        let n = declared.order.len();
        let mut computes: Vec<Quantity> = Quantity::ALL.to_vec();
        let mut answered: Vec<Quantity> = Vec::new();
        // The links each of poses and Jacobians was answered for.
        let mut answered_links: Vec<(Quantity, LinkId)> = Vec::new();
        let mut problems = Vec::new();
        let mut values = Vec::with_capacity(probes.len());
        for (k, p) in probes.iter().enumerate() {
            let q = declared.positions(&p.q);
            let qd = declared.rates(&p.qd);
            let qdd = declared.rates(&p.qdd);
            let tau = declared.torques(&p.tau);
            let mut v = Values::default();
            let note = |quantity: Quantity,
                        link: Option<&str>,
                        problems: &mut Vec<Problem>,
                        e: Option<NotAnswered>,
                        shape: &str| {
                let link = link.map(str::to_string);
                problems.push(match e {
                    Some(NotAnswered::Failed(e)) => Problem::Failed {
                        quantity,
                        state: k,
                        link,
                        message: e.to_string(),
                    },
                    _ => Problem::Shape {
                        quantity,
                        state: k,
                        link,
                        expected: shape.to_string(),
                    },
                });
            };
            for quantity in computes.clone() {
                let vector = |a: Answer<Vec<f64>>| a.map(|u| declared.vector(&u));
                let got: Result<Option<Vec<f64>>, NotAnswered> = match quantity {
                    Quantity::InverseDynamics => vector(engine.inverse_dynamics(&q, &qd, &qdd)),
                    Quantity::Gravity => vector(engine.gravity(&q)),
                    Quantity::Coriolis => vector(engine.coriolis(&q, &qd)),
                    Quantity::ForwardDynamics => engine
                        .forward_dynamics(&q, &qd, &tau)
                        .map(|u| declared.accelerations(&u)),
                    Quantity::MassMatrix => engine.mass_matrix(&q).map(|m| declared.matrix(&m)),
                    Quantity::Pose | Quantity::Jacobian => {
                        let mut all = Vec::with_capacity(links.len());
                        let mut any = false;
                        for &l in links {
                            let link = &model.link(l).name;
                            let a = if quantity == Quantity::Pose {
                                engine.pose(link, &q).map(|x| Some(declared.pose(&x)))
                            } else {
                                engine.jacobian(link, &q).map(|j| declared.jacobian(&j))
                            };
                            if !matches!(a, Err(NotAnswered::NotComputed))
                                && !answered_links.contains(&(quantity, l))
                            {
                                answered_links.push((quantity, l));
                            }
                            match a {
                                Ok(Some(x)) if x.iter().all(|e| e.is_finite()) => {
                                    any = true;
                                    all.push(Some(x));
                                }
                                Ok(Some(_)) => {
                                    any = true;
                                    problems.push(Problem::NotFinite {
                                        quantity,
                                        state: k,
                                        link: Some(link.clone()),
                                    });
                                    all.push(None);
                                }
                                Ok(None) => {
                                    any = true;
                                    note(
                                        quantity,
                                        Some(link),
                                        &mut problems,
                                        None,
                                        &format!("6×{n}"),
                                    );
                                    all.push(None);
                                }
                                Err(NotAnswered::NotComputed) => {
                                    if answered_links.contains(&(quantity, l)) {
                                        problems.push(Problem::Missing {
                                            quantity,
                                            state: k,
                                            link: Some(link.clone()),
                                        });
                                    }
                                    all.push(None);
                                }
                                Err(e) => {
                                    any = true;
                                    note(quantity, Some(link), &mut problems, Some(e), "");
                                    all.push(None);
                                }
                            }
                        }
                        if quantity == Quantity::Pose {
                            v.poses = all;
                        } else {
                            v.jacobians = all;
                        }
                        if any {
                            if !answered.contains(&quantity) {
                                answered.push(quantity);
                            }
                        } else if k == 0 {
                            computes.retain(|&x| x != quantity);
                        }
                        continue;
                    }
                };
                let shape = if quantity == Quantity::MassMatrix {
                    format!("{n}×{n}")
                } else {
                    n.to_string()
                };
                let slot = match quantity {
                    Quantity::InverseDynamics => &mut v.tau,
                    Quantity::Gravity => &mut v.g,
                    Quantity::Coriolis => &mut v.c,
                    Quantity::ForwardDynamics => &mut v.fd,
                    _ => &mut v.m,
                };
                match got {
                    Err(NotAnswered::NotComputed) => {
                        if answered.contains(&quantity) {
                            problems.push(Problem::Missing {
                                quantity,
                                state: k,
                                link: None,
                            });
                        } else if k == 0 {
                            computes.retain(|&x| x != quantity);
                        }
                        continue;
                    }
                    Err(e) => note(quantity, None, &mut problems, Some(e), &shape),
                    Ok(None) => note(quantity, None, &mut problems, None, &shape),
                    Ok(Some(x)) if x.iter().all(|e| e.is_finite()) => *slot = Some(x),
                    Ok(Some(_)) => problems.push(Problem::NotFinite {
                        quantity,
                        state: k,
                        link: None,
                    }),
                }
                if !answered.contains(&quantity) {
                    answered.push(quantity);
                }
            }
            values.push(v);
        }
        answered.sort();
        Asked {
            quantities: answered,
            values,
            problems,
        }
    }
}

/// Names the largest entry of a quantity.
fn entry_name(q: Quantity, k: usize, declared: &Declared, reference: &Reference<'_>) -> String {
    let n = declared.names.len();
    let joint = |i: usize| {
        format!(
            "joint `{}`",
            declared.names.get(i).map_or("?", String::as_str)
        )
    };
    match q {
        Quantity::MassMatrix => format!(
            "M[`{}`, `{}`]",
            declared.names.get(k / n).map_or("?", String::as_str),
            declared.names.get(k % n).map_or("?", String::as_str)
        ),
        Quantity::Pose => {
            let link = reference
                .links
                .get(k / 12)
                .map(|&l| reference.model.link(l).name.as_str());
            let (r, c) = ((k % 12) / 4, k % 4);
            format!(
                "link `{}` {}",
                link.unwrap_or("?"),
                if c == 3 {
                    format!("position {}", ["x", "y", "z"][r])
                } else {
                    format!("R[{r}, {c}]")
                }
            )
        }
        Quantity::Jacobian => {
            let per = 6 * n;
            let link = reference
                .links
                .get(k / per)
                .map(|&l| reference.model.link(l).name.as_str());
            let e = k % per;
            format!(
                "link `{}` {} row {}, {}",
                link.unwrap_or("?"),
                if e / n < 3 { "angular" } else { "linear" },
                e / n % 3,
                joint(e % n)
            )
        }
        _ => joint(k),
    }
}

/// Each quantity's largest difference over the states where the code answered.
pub(crate) fn compare(
    user: &[Values],
    ours: &[Values],
    tolerances: &[(Quantity, f64)],
    declared: &Declared,
    reference: &Reference<'_>,
) -> Vec<Check> {
    tolerances
        .iter()
        .map(|&(q, tol)| {
            let mut c = Check {
                quantity: q,
                states: 0,
                max_abs: 0.0,
                tolerance: tol,
                worst_state: 0,
                worst_entry: String::new(),
                agrees: true,
                oracles: Vec::new(),
            };
            let mut worst = (0.0, 0, 0);
            for (k, (u, o)) in user.iter().zip(ours).enumerate() {
                let (Some(a), Some(b)) = (differing_entries(q, u, o), o.entries(q)) else {
                    continue;
                };
                c.states += 1;
                let (d, at) = largest(&a, &b);
                if d > worst.0 || k == 0 {
                    worst = (d.max(worst.0), k, at);
                }
            }
            c.max_abs = worst.0;
            c.worst_state = worst.1;
            c.worst_entry = entry_name(q, worst.2, declared, reference);
            c.agrees = c.states > 0 && c.max_abs <= tol;
            c
        })
        .collect()
}

/// The code's entries of `q`, links it did not answer filled with semdyn's (so a
/// link it leaves out is not a difference).
pub(crate) fn differing_entries(q: Quantity, user: &Values, ours: &Values) -> Option<Vec<f64>> {
    let fill = |u: &[Option<Vec<f64>>], o: &[Option<Vec<f64>>]| {
        if u.iter().all(Option::is_none) {
            return None;
        }
        Some(
            u.iter()
                .zip(o)
                .flat_map(|(a, b)| a.clone().or_else(|| b.clone()).unwrap_or_default())
                .collect(),
        )
    };
    match q {
        Quantity::Pose => fill(&user.poses, &ours.poses),
        Quantity::Jacobian => fill(&user.jacobians, &ours.jacobians),
        _ => user.entries(q),
    }
}

/// The code's numbers against each library's, for a shipped case's states.
pub(crate) fn oracle_checks(
    checks: &mut [Check],
    g: &Golden,
    map: &[usize],
    user: &[Values],
    ours: &[Values],
) {
    let n = map.len();
    for c in checks.iter_mut() {
        for (oracle, record) in &g.oracles {
            if record.refused.is_some() || record.results.len() != g.states.len() {
                continue;
            }
            let pick = |v: &[f64]| -> Vec<f64> {
                map.iter()
                    .map(|&k| v.get(k).copied().unwrap_or(f64::NAN))
                    .collect()
            };
            let (mut theirs_max, mut ours_max, mut any) = (0.0f64, 0.0f64, false);
            for ((r, u), o) in record.results.iter().zip(user).zip(ours) {
                let lib = match c.quantity {
                    Quantity::InverseDynamics => pick(&r.tau),
                    Quantity::Gravity => pick(&r.g),
                    Quantity::Coriolis => pick(&r.c),
                    Quantity::ForwardDynamics => pick(&r.fd),
                    Quantity::MassMatrix => {
                        let mut m = Vec::with_capacity(n * n);
                        for &i in map {
                            for &j in map {
                                m.push(
                                    r.m.get(i)
                                        .and_then(|row| row.get(j))
                                        .copied()
                                        .unwrap_or(f64::NAN),
                                );
                            }
                        }
                        m
                    }
                    Quantity::Pose | Quantity::Jacobian => break,
                };
                let (Some(a), Some(b)) = (u.entries(c.quantity), o.entries(c.quantity)) else {
                    continue;
                };
                any = true;
                theirs_max = theirs_max.max(largest(&a, &lib).0);
                ours_max = ours_max.max(largest(&b, &lib).0);
            }
            if any {
                c.oracles.push(OracleCheck {
                    oracle: oracle.clone(),
                    version: record.version.clone(),
                    max_abs: theirs_max,
                    semdyn_max_abs: ours_max,
                });
            }
        }
    }
}
