//! `semdyn eval`: τ, g, C·q̇, M or FD for states given in a file, with any engine,
//! so that scripts can compare semdyn with anything else without writing Rust.
//!
//! States file, CSV: a header naming every column `q.<joint>`, `qd.<joint>`,
//! `qdd.<joint>` or `tau.<joint>` (joint names as in the model; SI units: rad, rad/s,
//! rad/s², N·m, or m, m/s, m/s², N for prismatic joints); lines starting with `#`
//! are comments; one state per row. JSON: `{"states": [{"q": [..], "qd": [..],
//! "qdd": [..], "tau": [..]}, ..]}` with vectors in the model's joint order (the
//! `joints` key, if present, must list that order). Missing velocity, acceleration
//! or torque columns are zero.
//!
//! External wrenches (for `--quantity tau`): CSV columns `w.<link>.<c>` with `c` one
//! of `fx fy fz mx my mz`, JSON `"external": [{"link": .., "force": [..], "moment":
//! [..]}]` per state; the wrench the environment exerts on the link, force (N) and
//! moment about the link origin (N·m) in the link's axes (KDL's `f_ext`, Pinocchio's
//! `fext`; see `semdyn::dynamics::ExternalWrench`).

use std::io::Write;
use std::path::{Path, PathBuf};

use semdyn::conventions::featherstone::FeatherstoneEngine;
use semdyn::conventions::kdl::KdlEngine;
use semdyn::dynamics::{
    Coupled, DynamicsEngine, ExternalWrench, JointSlice, TypedEngine, kinematics,
};
use semdyn::formats::table::{StateRow, StateTable, TableError};
use semdyn::formats::{Format, FormatError};
use semdyn::model::Model;

use super::{CliError, load};

/// Which engine evaluates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum EngineChoice {
    /// The typed engine.
    Typed,
    /// The KDL-style engine (serial chains).
    Kdl,
    /// The Featherstone-style engine.
    Featherstone,
}

/// What to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Quantity {
    /// Inverse dynamics τ(q, q̇, q̈).
    Tau,
    /// Gravity g(q).
    G,
    /// Coriolis and centrifugal C(q, q̇)·q̇.
    C,
    /// The mass matrix M(q), row-major.
    M,
    /// Forward dynamics q̈(q, q̇, τ).
    Fd,
    /// The Jacobian of `--link` (a link or a named frame), at its origin in world
    /// axes (Pinocchio LOCAL_WORLD_ALIGNED), 6×dof row-major, angular rows first
    /// (typed engine).
    JWorld,
    /// The same at its origin in its own axes (Pinocchio LOCAL).
    JBody,
}

/// One state of the states file, with its wrenches as the engines take them.
struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
    external: Vec<ExternalWrench>,
}

impl From<StateRow> for State {
    fn from(r: StateRow) -> State {
        let n = r.q.len();
        State {
            tau: r.tau.unwrap_or_else(|| vec![0.0; n]),
            external: r
                .external
                .into_iter()
                .map(|w| ExternalWrench::new(w.link, w.force, w.moment))
                .collect(),
            q: r.q,
            qd: r.qd,
            qdd: r.qdd,
        }
    }
}

pub struct Options {
    pub path: PathBuf,
    pub format: Option<Format>,
    pub states: PathBuf,
    pub engine: EngineChoice,
    pub quantity: Quantity,
    pub json: bool,
    pub link: Option<String>,
}

fn bad(path: &Path, message: String) -> CliError {
    CliError::Model {
        path: path.to_path_buf(),
        error: FormatError::Structure {
            element: "states".to_string(),
            message,
        },
    }
}

fn joint_names(model: &Model) -> Vec<String> {
    model.movable_joints().map(|j| j.name.clone()).collect()
}

/// The states file read and put in the model's joint order.
pub(super) fn read_states(path: &Path, model: &Model) -> Result<StateTable, CliError> {
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Model {
        path: path.to_path_buf(),
        error: FormatError::Io {
            path: path.display().to_string(),
            source,
        },
    })?;
    let table = |error: TableError| CliError::Table {
        path: path.to_path_buf(),
        error,
    };
    StateTable::parse(&text)
        .and_then(|t| t.in_order(&joint_names(model)))
        .map_err(table)
}

pub fn run(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    let model = load(&opt.path, opt.format)?;
    let engine: Box<dyn DynamicsEngine> = match opt.engine {
        EngineChoice::Typed => Box::new(TypedEngine::new(&model)),
        // The convention engines' formats have no mimic joint: coupled outside them.
        EngineChoice::Kdl => {
            Box::new(Coupled::new(&model, KdlEngine::new).map_err(CliError::Convert)?)
        }
        EngineChoice::Featherstone => {
            Box::new(Coupled::new(&model, FeatherstoneEngine::new).map_err(CliError::Convert)?)
        }
    };
    let joints = joint_names(&model);
    let states: Vec<State> = read_states(&opt.states, &model)?
        .rows
        .into_iter()
        .map(State::from)
        .collect();
    let view = semdyn::model::DynamicsView::new(&model);
    let jacobian_target = match opt.quantity {
        Quantity::JWorld | Quantity::JBody => {
            let name = opt.link.as_deref().ok_or_else(|| {
                bad(
                    &opt.states,
                    "a Jacobian needs --link <link or frame name>".to_string(),
                )
            })?;
            if model.link_id(name).is_none() && !model.frames().iter().any(|f| f.name == name) {
                return Err(bad(
                    &opt.states,
                    format!("the model has no link or frame `{name}`"),
                ));
            }
            name
        }
        _ => "",
    };
    let mut results: Vec<Vec<f64>> = Vec::with_capacity(states.len());
    for (i, s) in states.iter().enumerate() {
        if !s.external.is_empty() && opt.quantity != Quantity::Tau {
            return Err(bad(
                &opt.states,
                format!(
                    "state {i}: external wrenches are evaluated with --quantity tau only, not {:?}",
                    opt.quantity
                ),
            ));
        }
        let (q, qd, qdd, tau) = (
            JointSlice::positions(&s.q),
            JointSlice::velocities(&s.qd),
            JointSlice::accelerations(&s.qdd),
            JointSlice::torques(&s.tau),
        );
        let evaluate = || -> Result<Vec<f64>, Box<dyn std::error::Error>> {
            Ok(match opt.quantity {
                Quantity::Tau => engine
                    .inverse_dynamics_with_wrenches(q, qd, qdd, &s.external)?
                    .as_slice()
                    .to_vec(),
                Quantity::G => engine.gravity(q)?.as_slice().to_vec(),
                Quantity::C => engine.coriolis(q, qd)?.as_slice().to_vec(),
                Quantity::M => engine.mass_matrix(q)?.transpose().as_slice().to_vec(),
                Quantity::Fd => engine.forward_dynamics(q, qd, tau)?.as_slice().to_vec(),
                Quantity::JWorld | Quantity::JBody => {
                    let axes = if opt.quantity == Quantity::JWorld {
                        kinematics::JacobianAxes::WorldAligned
                    } else {
                        kinematics::JacobianAxes::Local
                    };
                    kinematics::frame_jacobian(&model, &view, &s.q, jacobian_target, axes)?
                        .transpose()
                        .as_slice()
                        .to_vec()
                }
            })
        };
        let r = evaluate().map_err(|e| bad(&opt.states, format!("state {i}: {e}")))?;
        results.push(r);
    }
    let name = format!("{:?}", opt.quantity).to_lowercase();
    if opt.json {
        let v = serde_json::json!({
            "model": model.name,
            "engine": engine.name(),
            "quantity": name,
            "joints": joints,
            "layout": match opt.quantity {
                Quantity::M => "row-major dof×dof",
                Quantity::JWorld | Quantity::JBody => "row-major 6×dof, rows ωx ωy ωz vx vy vz",
                _ => "one value per joint",
            },
            "results": results,
        });
        super::print_json(out, &v)?;
    } else {
        let header: Vec<String> = match opt.quantity {
            Quantity::M => joints
                .iter()
                .flat_map(|a| joints.iter().map(move |b| format!("M.{a}.{b}")))
                .collect(),
            Quantity::JWorld | Quantity::JBody => ["wx", "wy", "wz", "vx", "vy", "vz"]
                .iter()
                .flat_map(|r| joints.iter().map(move |b| format!("J.{r}.{b}")))
                .collect(),
            _ => joints.iter().map(|j| format!("{name}.{j}")).collect(),
        };
        writeln!(
            out,
            "# semdyn eval: {} engine on `{}`, SI units",
            engine.name(),
            model.name
        )?;
        writeln!(out, "{}", header.join(","))?;
        for r in &results {
            let cells: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
            writeln!(out, "{}", cells.join(","))?;
        }
    }
    Ok(0)
}
