//! Conformance against the real libraries: every golden file under
//! `conformance/golden/` (written by `conformance/regenerate` from Pinocchio, Orocos
//! KDL and MuJoCo; see `conformance/README.md`) is checked against all three semdyn
//! engines: τ, τ with an external wrench, g, C·q̇, M and FD per state, and each
//! library's own per-link inertial data against semdyn's prediction of it (the
//! library's convention applied to the model: KDL per segment in the tip frame,
//! Pinocchio and MuJoCo per body after fixed joints are merged, Pinocchio's universe
//! holding the root). A library that refused the model must be one semdyn predicts
//! to refuse it.

use std::path::{Path, PathBuf};

use nalgebra::{DMatrix, Matrix3, Vector3};
use semdyn::conventions::featherstone::FeatherstoneEngine;
use semdyn::conventions::kdl::KdlEngine;
use semdyn::dynamics::{DynamicsEngine, ExternalWrench, TypedEngine};
use semdyn::model::lint::consumers::ConsumerTable;
use semdyn::model::{DynamicsView, Model};
use semdyn::semantics::InertiaCoords;
use serde_json::Value;

/// The agreement asked of every quantity: relative to the larger magnitude of the
/// two vectors (or matrices), with an absolute floor for values near zero.
const RELATIVE: f64 = 1e-9;
const ABSOLUTE: f64 = 1e-12;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn golden_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("conformance/golden"))
        .expect("conformance/golden exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("rows").iter().map(numbers).collect()
}

/// `a` and `b` agree to [`RELATIVE`] of their largest entry, or [`ABSOLUTE`].
fn agree(a: &[f64], b: &[f64]) -> Result<(), String> {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().chain(b).fold(0.0f64, |m, x| m.max(x.abs()));
    let allowed = (RELATIVE * scale).max(ABSOLUTE);
    let (k, worst) = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .enumerate()
        .fold((0, 0.0f64), |(k, w), (i, d)| {
            if d > w || d.is_nan() { (i, d) } else { (k, w) }
        });
    if worst <= allowed {
        Ok(())
    } else {
        Err(format!(
            "entry {k}: {} vs {} (difference {worst:.3e}, allowed {allowed:.3e})",
            a[k], b[k]
        ))
    }
}

/// A case's golden file, with the model and the map from the golden joint order to
/// semdyn's `q` order.
struct Case {
    name: String,
    golden: Value,
    model: Model,
    /// `to_semdyn[k]` = the golden index of semdyn's joint `k`.
    to_semdyn: Vec<usize>,
}

impl Case {
    fn load(path: &Path) -> Case {
        let golden: Value =
            serde_json::from_str(&std::fs::read_to_string(path).expect("readable")).expect("JSON");
        let name = golden["case"].as_str().expect("case").to_string();
        let model_path = root().join(golden["model"].as_str().expect("model"));
        let model = semdyn::formats::read(&model_path, None)
            .unwrap_or_else(|e| panic!("{name}: {}: {e}", model_path.display()));
        let joints: Vec<&str> = golden["joints"]
            .as_array()
            .expect("joints")
            .iter()
            .map(|j| j.as_str().expect("name"))
            .collect();
        let to_semdyn = model
            .movable_joints()
            .map(|j| {
                joints
                    .iter()
                    .position(|n| *n == j.name)
                    .unwrap_or_else(|| panic!("{name}: joint `{}` not in the golden file", j.name))
            })
            .collect();
        Case {
            name,
            golden,
            model,
            to_semdyn,
        }
    }

    /// A golden joint vector in semdyn's order.
    fn vector(&self, v: &Value) -> Vec<f64> {
        let x = numbers(v);
        self.to_semdyn.iter().map(|&g| x[g]).collect()
    }

    /// A golden joint-space matrix in semdyn's order, row-major.
    fn matrix(&self, v: &Value) -> Vec<f64> {
        let m = matrix(v);
        let mut out = Vec::new();
        for &i in &self.to_semdyn {
            for &j in &self.to_semdyn {
                out.push(m[i][j]);
            }
        }
        out
    }
}

/// The model as KDL's chain holds it, when the golden file says `getChain` dropped
/// links; the movable joints are the same.
fn kdl_chain(case: &Case, data: &Value) -> Option<Model> {
    let chain = data.get("chain")?;
    if chain["dropped"].as_array().is_none_or(|d| d.is_empty()) {
        return None;
    }
    let tip = chain["tip"].as_str().expect("tip");
    let model = case
        .model
        .chain_to(tip)
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let names = |m: &Model| {
        m.movable_joints()
            .map(|j| j.name.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&model), names(&case.model), "{}", case.name);
    Some(model)
}

/// Whether some chain from the root to a link holds every movable joint (what KDL's
/// `Tree::getChain` needs to give joint torques for the whole model).
fn holds_a_kdl_chain(model: &Model) -> bool {
    let dof = model.movable_joints().count();
    model.links().iter().any(|l| {
        model
            .chain_to(&l.name)
            .is_ok_and(|c| c.movable_joints().count() == dof)
    })
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

/// Every semdyn engine of the model (KDL-style on chains only).
fn engines(model: &Model) -> Vec<Box<dyn DynamicsEngine>> {
    let mut out: Vec<Box<dyn DynamicsEngine>> = vec![
        Box::new(TypedEngine::new(model)),
        Box::new(FeatherstoneEngine::new(model).expect("a Featherstone tree")),
    ];
    if let Ok(k) = KdlEngine::new(model) {
        out.push(Box::new(k));
    }
    out
}

#[test]
fn every_engine_matches_every_oracle_on_every_golden_state() {
    let files = golden_files();
    assert!(files.len() >= 8, "only {} golden files", files.len());
    let mut compared = 0usize;
    let mut failures = Vec::new();
    for path in &files {
        let case = Case::load(path);
        let states = case.golden["states"].as_array().expect("states");
        let wrench_link = case.golden["wrench_link"].as_str().expect("wrench_link");
        let full_model = engines(&case.model);
        for (oracle, data) in case.golden["oracles"].as_object().expect("oracles") {
            if data.get("refused").is_some() {
                continue;
            }
            // KDL's getChain drops the links off its chain (K2): semdyn predicts its
            // numbers by dropping them too.
            let chain_only;
            let engines = match kdl_chain(&case, data) {
                Some(chain) => {
                    chain_only = engines(&chain);
                    &chain_only
                }
                None => &full_model,
            };
            let results = data["results"].as_array().expect("results");
            assert_eq!(results.len(), states.len(), "{} / {oracle}", case.name);
            for (k, (s, r)) in states.iter().zip(results).enumerate() {
                let (q, qd, qdd, tau_in) = (
                    case.vector(&s["q"]),
                    case.vector(&s["qd"]),
                    case.vector(&s["qdd"]),
                    case.vector(&s["tau"]),
                );
                let w = numbers(&s["wrench"]);
                let push = [ExternalWrench::new(
                    wrench_link,
                    [w[0], w[1], w[2]],
                    [w[3], w[4], w[5]],
                )];
                for e in engines {
                    let mut check = |what: &str, ours: Vec<f64>, theirs: Vec<f64>| {
                        compared += 1;
                        if let Err(m) = agree(&ours, &theirs) {
                            failures.push(format!(
                                "{} state {k} ({}): {what}, {} vs {oracle}: {m}",
                                case.name,
                                s["kind"],
                                e.name()
                            ));
                        }
                    };
                    let tau = e.inverse_dynamics(&q, &qd, &qdd).expect("tau");
                    check("tau", tau.as_slice().to_vec(), case.vector(&r["tau"]));
                    if r.get("tau_ext").is_some() {
                        let pushed = e
                            .inverse_dynamics_with_wrenches(&q, &qd, &qdd, &push)
                            .expect("tau with the wrench");
                        check(
                            "tau_ext",
                            pushed.as_slice().to_vec(),
                            case.vector(&r["tau_ext"]),
                        );
                    }
                    let g = e.gravity(&q).expect("g");
                    check("g", g.as_slice().to_vec(), case.vector(&r["g"]));
                    let c = e.coriolis(&q, &qd).expect("c");
                    check("C qd", c.as_slice().to_vec(), case.vector(&r["c"]));
                    let m = e.mass_matrix(&q).expect("M");
                    check("M", row_major(&m), case.matrix(&r["m"]));
                    let fd = e.forward_dynamics(&q, &qd, &tau_in).expect("FD");
                    check("FD", fd.as_slice().to_vec(), case.vector(&r["fd"]));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} disagreements:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(compared > 1000, "only {compared} comparisons");
    eprintln!("{compared} comparisons of semdyn's engines with the oracles");
}

/// Mass, CoM and inertia about the CoM of inertia coordinates (about the frame
/// origin, in its axes).
fn com_form(c: &InertiaCoords<f64>) -> (f64, Vector3<f64>, Matrix3<f64>) {
    (
        c.mass,
        c.com().unwrap_or_else(Vector3::zeros),
        c.about_com(),
    )
}

fn check_link(
    case: &str,
    oracle: &str,
    entry: &Value,
    predicted: (f64, Vector3<f64>, Matrix3<f64>),
    failures: &mut Vec<String>,
) {
    let link = entry["link"].as_str().unwrap_or("?");
    let mass = entry["mass"].as_f64().expect("mass");
    let com = numbers(&entry["com"]);
    let inertia: Vec<f64> = matrix(&entry["inertia"]).into_iter().flatten().collect();
    let (m, c, i) = predicted;
    let ours_i: Vec<f64> = i.transpose().as_slice().to_vec();
    for (what, result) in [
        ("mass", agree(&[m], &[mass])),
        // A massless body's CoM is arbitrary (each library has its own default).
        (
            "CoM",
            if m == 0.0 {
                Ok(())
            } else {
                agree(c.as_slice(), &com)
            },
        ),
        ("inertia about the CoM", agree(&ours_i, &inertia)),
    ] {
        if let Err(e) = result {
            failures.push(format!("{case} / {oracle} link `{link}`: {what}: {e}"));
        }
    }
}

#[test]
fn semdyn_predicts_each_librarys_own_link_inertias_and_refusals() {
    let mut failures = Vec::new();
    let mut links = 0;
    for path in golden_files() {
        let case = Case::load(&path);
        let view = DynamicsView::new(&case.model);
        let table = ConsumerTable::new(&case.model);
        let body_named = |name: &str| view.bodies().iter().position(|b| b.name == name);
        for (oracle, data) in case.golden["oracles"].as_object().expect("oracles") {
            // A library refuses the model exactly when semdyn predicts it: KDL when no
            // chain from the root holds every movable joint, MuJoCo when a moving
            // body has no mass (M5).
            let predicted = match oracle.as_str() {
                "kdl" => !holds_a_kdl_chain(&case.model),
                "mujoco" => !table.mujoco_refuses.is_empty(),
                _ => false,
            };
            let refused = data.get("refused");
            if predicted != refused.is_some() {
                failures.push(format!(
                    "{} / {oracle}: refusal predicted {predicted}, library said {refused:?}",
                    case.name
                ));
            }
            if refused.is_some() {
                continue;
            }
            for entry in data["links"].as_array().expect("links") {
                links += 1;
                let link = entry["link"].as_str().expect("link name");
                let predicted = match oracle.as_str() {
                    // KDL: per segment, the source link's own inertia in its frame
                    // (kdl_parser drops only the root's, which is no segment).
                    "kdl" => {
                        let id = case.model.link_id(link).expect("a model link");
                        com_form(case.model.link(id).inertial.effective().as_coords())
                    }
                    // Pinocchio: per joint body after merging; the universe holds the
                    // root body. MuJoCo: per body after fusestatic.
                    _ => {
                        let body = if entry.get("joint").and_then(Value::as_str) == Some("universe")
                        {
                            Some(0)
                        } else {
                            body_named(link)
                        };
                        match body {
                            Some(b) => com_form(view.bodies()[b].inertia.as_coords()),
                            None => {
                                failures.push(format!(
                                    "{} / {oracle}: body `{link}` is not a semdyn body",
                                    case.name
                                ));
                                continue;
                            }
                        }
                    }
                };
                check_link(&case.name, oracle, entry, predicted, &mut failures);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(links > 50, "only {links} link readings");
}
