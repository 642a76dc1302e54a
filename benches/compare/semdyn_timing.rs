//! semdyn's side of the side-by-side speed comparison (`benches/compare/run`): the
//! same contract as the C++ programs timing Pinocchio, KDL and MuJoCo
//! (`benches/compare/README.md`).
//!
//! ```text
//! compare_timing check --model URDF --samples FILE --label LABEL
//! compare_timing time  --model URDF --samples FILE --label LABEL [--quick]
//! ```
//!
//! `check` prints semdyn's results on every sample (JSON lines, in the samples' joint
//! order), so the harness can compare them with the other libraries before anything
//! is timed; `time` prints ns per call for each run, timed as the C++ programs time
//! theirs (warm-up, calibration to ~20 ms per run, 21 runs, the inputs cycling over
//! the samples, every result into a sink). On every model, the runtime engine
//! [`TypedEngine`] on its workspace (the model loaded at run time): `rnea_runtime`,
//! `gravity_runtime`, `mass_matrix_runtime`, `forward_dynamics_runtime` and
//! `rnea_batch_runtime` (10⁴ states per call, per state). On a serial chain of 5 or 7
//! joints, [`FixedChain`] too: `rnea`, `gravity`, `mass_matrix`, `forward_dynamics`,
//! `rnea_batch`. Variants: `typed` (the engine as a user calls it, semantic types and
//! all) and `untyped` (the same RNEA on the raw coordinate kernels), whose ratio shows
//! what the types cost. Built with the bench profile (fat LTO, one codegen unit):
//! `cargo build --profile bench --example compare_timing`.

use semdyn::dynamics::JointSlice;
use std::hint::black_box;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use semdyn::dynamics::TypedEngine;
use semdyn::dynamics::fixed::FixedChain;
use semdyn::model::{DynamicsView, Model};

#[path = "../support/raw_rnea.rs"]
mod raw_rnea;

/// The command line.
struct Args {
    check: bool,
    model: String,
    samples: String,
    label: String,
    quick: bool,
}

fn parse_args() -> Result<Args, String> {
    let usage =
        "usage: compare_timing check|time --model URDF --samples FILE --label LABEL [--quick]";
    let mut it = std::env::args().skip(1);
    let check = match it.next().as_deref() {
        Some("check") => true,
        Some("time") => false,
        _ => return Err(usage.to_string()),
    };
    let (mut model, mut samples, mut label, mut quick) = (None, None, None, false);
    while let Some(k) = it.next() {
        let mut value = || it.next().ok_or(format!("option {k} needs a value"));
        match k.as_str() {
            "--model" => model = Some(value()?),
            "--samples" => samples = Some(value()?),
            "--label" => label = Some(value()?),
            "--quick" => quick = true,
            _ => return Err(format!("unknown option {k}\n{usage}")),
        }
    }
    match (model, samples, label) {
        (Some(model), Some(samples), Some(label)) => Ok(Args {
            check,
            model,
            samples,
            label,
            quick,
        }),
        _ => Err(usage.to_string()),
    }
}

/// The samples: q, q̇, q̈, τ per state, in semdyn's DOF order (the file's order is
/// mapped by joint name when it names its joints), and how to give results back in
/// the file's order.
struct Samples {
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    qdd: Vec<Vec<f64>>,
    tau: Vec<Vec<f64>>,
    /// `order[i]`: semdyn's index of the file's joint `i`.
    order: Vec<usize>,
}

impl Samples {
    /// A joint-space vector in semdyn's order, in the file's order.
    fn to_file(&self, v: &[f64]) -> Vec<f64> {
        self.order.iter().map(|&k| v[k]).collect()
    }

    /// A mass matrix in semdyn's order (row-major `n × n`), in the file's order.
    fn matrix_to_file(&self, m: &[f64]) -> Vec<f64> {
        let n = self.order.len();
        let mut out = Vec::with_capacity(n * n);
        for &r in &self.order {
            for &c in &self.order {
                out.push(m[r * n + c]);
            }
        }
        out
    }
}

/// Line 1 `n count`, an optional line `joints NAME…` (the DOF order of the rows),
/// then `count` lines of 4n numbers. `names` are semdyn's DOF names in its order.
fn read_samples(path: &str, names: &[String]) -> Result<Samples, String> {
    let dof = names.len();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut numbers = text.split_whitespace().peekable();
    let mut header = || -> Result<usize, String> {
        numbers
            .next()
            .and_then(|t| t.parse().ok())
            .ok_or(format!("{path}: line 1 must be `n count`"))
    };
    let (n, count) = (header()?, header()?);
    if n != dof {
        return Err(format!("{path}: {n} joints, the model has {dof}"));
    }
    let order: Vec<usize> = if numbers.peek() == Some(&"joints") {
        let _joints_word = numbers.next();
        (0..n)
            .map(|_| {
                let name = numbers
                    .next()
                    .ok_or(format!("{path}: the joints line names fewer than {n}"))?;
                names
                    .iter()
                    .position(|m| m == name)
                    .ok_or(format!("{path}: joint {name} is not a joint of the model"))
            })
            .collect::<Result<_, _>>()?
    } else {
        (0..n).collect()
    };
    let mut seen = vec![false; n];
    for &k in &order {
        if std::mem::replace(&mut seen[k], true) {
            return Err(format!("{path}: joint {} named twice", names[k]));
        }
    }
    let values: Vec<f64> = numbers
        .map(|t| {
            t.parse()
                .map_err(|_| format!("{path}: `{t}` is not a number"))
        })
        .collect::<Result<_, _>>()?;
    if values.len() != 4 * n * count {
        return Err(format!(
            "{path}: {} numbers after the header, `{n} {count}` announces {}",
            values.len(),
            4 * n * count
        ));
    }
    let part = |p: usize| -> Vec<Vec<f64>> {
        values
            .chunks(4 * n)
            .map(|row| {
                let file = &row[p * n..(p + 1) * n];
                let mut ours = vec![0.0; n];
                for (i, &k) in order.iter().enumerate() {
                    ours[k] = file[i];
                }
                ours
            })
            .collect()
    };
    Ok(Samples {
        q: part(0),
        qd: part(1),
        qdd: part(2),
        tau: part(3),
        order,
    })
}

/// The start of a JSON line (the names are plain identifiers, nothing to escape).
fn head(variant: &str, label: &str, algo: &str, detail: &str) -> String {
    format!(
        "{{\"lib\":\"semdyn\",\"variant\":\"{variant}\",\"model\":\"{label}\",\"algo\":\"{algo}\",\"detail\":\"{detail}\""
    )
}

fn print_check(variant: &str, label: &str, algo: &str, detail: &str, values: &[Vec<f64>]) {
    let rows: Vec<String> = values
        .iter()
        .map(|r| {
            let v: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
            format!("[{}]", v.join(","))
        })
        .collect();
    println!(
        "{},\"values\":[{}]}}",
        head(variant, label, algo, detail),
        rows.join(",")
    );
}

/// `calls` calls of `f(k)`, `k` cycling over `count` samples; the elapsed ns.
fn batch(f: &mut impl FnMut(usize) -> f64, calls: u64, count: usize) -> f64 {
    let mut acc = 0.0;
    let mut k = 0;
    let t0 = Instant::now();
    for _ in 0..calls {
        acc += f(k);
        k += 1;
        if k == count {
            k = 0;
        }
    }
    let ns = t0.elapsed().as_secs_f64() * 1e9;
    let _ = black_box(acc);
    ns
}

/// Warm-up, calibration and the runs, as the C++ harness does them; one JSON line.
/// `per_call` states per call of `f` (a batch call covers many states).
fn time_algo(
    (variant, label, algo, detail): (&str, &str, &str, &str),
    quick: bool,
    count: usize,
    per_call: usize,
    mut f: impl FnMut(usize) -> f64,
) {
    let target = if quick { 2e6 } else { 20e6 };
    let runs = if quick { 3 } else { 21 };
    let mut calls = 1u64;
    let mut t = batch(&mut f, calls, count);
    while t < target / 5.0 {
        calls *= 2;
        t = batch(&mut f, calls, count);
    }
    calls = ((calls as f64 * target / t) as u64).max(1);
    let _ = batch(&mut f, calls, count);
    let per_state = (calls * per_call as u64) as f64;
    let ns: Vec<String> = (0..runs)
        .map(|_| format!("{:.3}", batch(&mut f, calls, count) / per_state))
        .collect();
    println!(
        "{},\"calls_per_run\":{calls},\"runs_ns\":[{}]}}",
        head(variant, label, algo, detail),
        ns.join(",")
    );
}

/// A result's first entry (what the timed loops sum into their sink), NaN for an error.
fn first_of<T: std::ops::Deref<Target = [f64]>, E>(r: Result<T, E>) -> f64 {
    r.map(|t| t[0]).unwrap_or(f64::NAN)
}

fn run(args: &Args) -> Result<(), String> {
    let model: Model = semdyn::formats::read(Path::new(&args.model), None)
        .map_err(|e| format!("{}: {e}", args.model))?;
    let names: Vec<String> = model.movable_joints().map(|j| j.name.clone()).collect();
    let s = read_samples(&args.samples, &names)?;
    run_runtime(args, &model, &s)?;
    // `FixedChain<N>` is a serial chain of a size known at compile time.
    match (model.is_chain(), model.dof()) {
        (true, 5) => run_fixed::<5>(args, &model, &s),
        (true, 7) => run_fixed::<7>(args, &model, &s),
        _ => Ok(()),
    }
}

/// Check or time the runtime engine [`TypedEngine`] on its workspace, on any model:
/// RNEA (with its untyped twin), g, M and FD; no timed call allocates.
fn run_runtime(args: &Args, model: &Model, s: &Samples) -> Result<(), String> {
    let engine = TypedEngine::new(model);
    let mut ws = engine.workspace();
    let view = DynamicsView::new(model);
    let raw_tree = raw_rnea::RawTree::new(&view);
    let mut raw_ws = raw_tree.workspace();
    let count = s.q.len();
    let label = args.label.as_str();
    let err = |e: semdyn::dynamics::StateError| e.to_string();
    let (q, qd, qdd, tau) = (&s.q, &s.qd, &s.qdd, &s.tau);
    let pos = |k: usize| JointSlice::positions(&q[k]);
    let vel = |k: usize| JointSlice::velocities(&qd[k]);
    let acc = |k: usize| JointSlice::accelerations(&qdd[k]);
    let trq = |k: usize| JointSlice::torques(&tau[k]);
    if args.check {
        let (mut rnea, mut twin, mut g, mut m, mut fd) = (vec![], vec![], vec![], vec![], vec![]);
        for k in 0..count {
            let t = engine
                .inverse_dynamics_in(&mut ws, pos(k), vel(k), acc(k))
                .map_err(err)?;
            rnea.push(s.to_file(&t));
            let t = raw_tree
                .inverse_dynamics(&mut raw_ws, &q[k], &qd[k], &qdd[k])
                .map_err(err)?;
            twin.push(s.to_file(t));
            g.push(s.to_file(&engine.gravity_in(&mut ws, pos(k)).map_err(err)?));
            let mk = engine.mass_matrix_in(&mut ws, pos(k)).map_err(err)?;
            let row_major: Vec<f64> = mk.transpose().iter().copied().collect();
            m.push(s.matrix_to_file(&row_major));
            let a = engine
                .forward_dynamics_in(&mut ws, pos(k), vel(k), trq(k))
                .map_err(err)?;
            fd.push(s.to_file(&a));
        }
        let n = model.dof();
        let flat = |v: &[Vec<f64>]| v.concat();
        let mut btau = vec![0.0; count * n];
        let _ = engine
            .inverse_dynamics_batch_in(
                &mut ws,
                JointSlice::positions(&flat(q)),
                JointSlice::velocities(&flat(qd)),
                JointSlice::accelerations(&flat(qdd)),
                &mut btau,
            )
            .map_err(|e| e.to_string())?;
        let batch: Vec<Vec<f64>> = btau.chunks(n.max(1)).map(|t| s.to_file(t)).collect();
        let rows = [
            (
                "typed",
                "rnea_runtime",
                "TypedEngine::inverse_dynamics_in",
                &rnea,
            ),
            (
                "typed",
                "rnea_batch_runtime",
                "TypedEngine::inverse_dynamics_batch_in",
                &batch,
            ),
            (
                "untyped",
                "rnea_runtime",
                "raw twin of TypedEngine::inverse_dynamics_in",
                &twin,
            ),
            ("typed", "gravity_runtime", "TypedEngine::gravity_in", &g),
            (
                "typed",
                "mass_matrix_runtime",
                "TypedEngine::mass_matrix_in",
                &m,
            ),
            (
                "typed",
                "forward_dynamics_runtime",
                "TypedEngine::forward_dynamics_in",
                &fd,
            ),
        ];
        for (variant, algo, detail, values) in rows {
            print_check(variant, label, algo, detail, values);
        }
        return Ok(());
    }
    let quick = args.quick;
    time_algo(
        (
            "typed",
            label,
            "rnea_runtime",
            "TypedEngine::inverse_dynamics_in (workspace)",
        ),
        quick,
        count,
        1,
        |k| first_of(engine.inverse_dynamics_in(&mut ws, pos(k), vel(k), acc(k))),
    );
    // The pair that shows what the types cost: the runtime engine's typed RNEA and its
    // untyped twin on the same kernels.
    time_algo(
        (
            "untyped",
            label,
            "rnea_runtime",
            "raw twin of TypedEngine::inverse_dynamics_in (workspace)",
        ),
        quick,
        count,
        1,
        |k| {
            raw_tree
                .inverse_dynamics(&mut raw_ws, &q[k], &qd[k], &qdd[k])
                .map(|t| t[0])
                .unwrap_or(f64::NAN)
        },
    );
    time_algo(
        (
            "typed",
            label,
            "gravity_runtime",
            "TypedEngine::gravity_in (workspace)",
        ),
        quick,
        count,
        1,
        |k| first_of(engine.gravity_in(&mut ws, pos(k))),
    );
    time_algo(
        (
            "typed",
            label,
            "mass_matrix_runtime",
            "TypedEngine::mass_matrix_in (CRBA; workspace)",
        ),
        quick,
        count,
        1,
        |k| {
            engine
                .mass_matrix_in(&mut ws, pos(k))
                .map(|m| m[(0, 0)])
                .unwrap_or(f64::NAN)
        },
    );
    time_algo(
        (
            "typed",
            label,
            "forward_dynamics_runtime",
            "TypedEngine::forward_dynamics_in (CRBA, RNEA bias, tree LtL; workspace)",
        ),
        quick,
        count,
        1,
        |k| first_of(engine.forward_dynamics_in(&mut ws, pos(k), vel(k), trq(k))),
    );
    // A batch of 10⁴ states (the samples repeated), per state.
    let n = model.dof();
    let repeat =
        |v: &[Vec<f64>]| -> Vec<f64> { (0..BATCH).flat_map(|i| v[i % count].clone()).collect() };
    let (bq, bqd, bqdd) = (repeat(q), repeat(qd), repeat(qdd));
    let mut btau = vec![0.0; BATCH * n];
    time_algo(
        (
            "typed",
            label,
            "rnea_batch_runtime",
            "TypedEngine::inverse_dynamics_batch_in over 10^4 states",
        ),
        quick,
        1,
        BATCH,
        |_| match engine.inverse_dynamics_batch_in(
            &mut ws,
            JointSlice::positions(&bq),
            JointSlice::velocities(&bqd),
            JointSlice::accelerations(&bqdd),
            &mut btau,
        ) {
            Ok(t) => t.iter().step_by(n.max(1)).sum(),
            Err(_) => f64::NAN,
        },
    );
    Ok(())
}

/// The states of a batch call: the samples repeated.
const BATCH: usize = 10_000;

/// Check or time [`FixedChain`] on an `N`-joint chain (the samples as arrays): RNEA
/// (with its untyped twin), g, M, FD and the RNEA over a batch of 10⁴ states.
fn run_fixed<const N: usize>(args: &Args, model: &Model, s: &Samples) -> Result<(), String> {
    let chain = FixedChain::<N>::new(model).map_err(|e| e.to_string())?;
    let view = DynamicsView::new(model);
    let raw_chain = raw_rnea::RawChain::<N>::new(&view);
    let arrays = |v: &[Vec<f64>]| -> Vec<[f64; N]> {
        v.iter().map(|r| core::array::from_fn(|i| r[i])).collect()
    };
    let (q, qd, qdd, tau) = (arrays(&s.q), arrays(&s.qd), arrays(&s.qdd), arrays(&s.tau));
    let count = q.len();
    let label = args.label.as_str();
    let err = |e: semdyn::dynamics::StateError| e.to_string();
    if args.check {
        let (mut rnea, mut raw, mut g, mut m, mut fd) = (vec![], vec![], vec![], vec![], vec![]);
        for k in 0..count {
            let t = chain
                .inverse_dynamics(&q[k], &qd[k], &qdd[k])
                .map_err(err)?;
            rnea.push(s.to_file(&t));
            let t = raw_chain
                .inverse_dynamics(&q[k], &qd[k], &qdd[k])
                .map_err(err)?;
            raw.push(s.to_file(&t));
            g.push(s.to_file(&chain.gravity(&q[k]).map_err(err)?));
            m.push(s.matrix_to_file(&chain.mass_matrix(&q[k]).map_err(err)?.concat()));
            let a = chain
                .forward_dynamics(&q[k], &qd[k], &tau[k])
                .map_err(err)?;
            fd.push(s.to_file(&a));
        }
        let mut btau = vec![[0.0; N]; count];
        chain
            .inverse_dynamics_batch(&q, &qd, &qdd, &mut btau)
            .map_err(|e| e.to_string())?;
        let batch: Vec<Vec<f64>> = btau.iter().map(|t| s.to_file(t)).collect();
        let rows = [
            ("typed", "rnea", "FixedChain::inverse_dynamics", &rnea),
            (
                "typed",
                "rnea_batch",
                "FixedChain::inverse_dynamics_batch",
                &batch,
            ),
            (
                "untyped",
                "rnea",
                "raw twin of FixedChain::inverse_dynamics",
                &raw,
            ),
            ("typed", "gravity", "FixedChain::gravity", &g),
            ("typed", "mass_matrix", "FixedChain::mass_matrix", &m),
            (
                "typed",
                "forward_dynamics",
                "FixedChain::forward_dynamics",
                &fd,
            ),
        ];
        for (variant, algo, detail, values) in rows {
            print_check(variant, label, algo, detail, values);
        }
        return Ok(());
    }
    let quick = args.quick;
    let first = |r: Result<[f64; N], _>| r.map(|t| t[0]).unwrap_or(f64::NAN);
    time_algo(
        ("typed", label, "rnea", "FixedChain::inverse_dynamics"),
        quick,
        count,
        1,
        |k| first(chain.inverse_dynamics(&q[k], &qd[k], &qdd[k])),
    );
    time_algo(
        (
            "untyped",
            label,
            "rnea",
            "raw twin of FixedChain::inverse_dynamics",
        ),
        quick,
        count,
        1,
        |k| first(raw_chain.inverse_dynamics(&q[k], &qd[k], &qdd[k])),
    );
    time_algo(
        ("typed", label, "gravity", "FixedChain::gravity"),
        quick,
        count,
        1,
        |k| first(chain.gravity(&q[k])),
    );
    time_algo(
        (
            "typed",
            label,
            "mass_matrix",
            "FixedChain::mass_matrix (CRBA)",
        ),
        quick,
        count,
        1,
        |k| {
            chain
                .mass_matrix(&q[k])
                .map(|m| m[0][0])
                .unwrap_or(f64::NAN)
        },
    );
    time_algo(
        (
            "typed",
            label,
            "forward_dynamics",
            "FixedChain::forward_dynamics (CRBA, RNEA bias, Cholesky)",
        ),
        quick,
        count,
        1,
        |k| first(chain.forward_dynamics(&q[k], &qd[k], &tau[k])),
    );
    // A batch of 10⁴ states (the samples repeated), per state.
    let (bq, bqd, bqdd): (Vec<[f64; N]>, Vec<[f64; N]>, Vec<[f64; N]>) = (
        (0..BATCH).map(|i| q[i % count]).collect(),
        (0..BATCH).map(|i| qd[i % count]).collect(),
        (0..BATCH).map(|i| qdd[i % count]).collect(),
    );
    let mut btau = vec![[0.0; N]; BATCH];
    time_algo(
        (
            "typed",
            label,
            "rnea_batch",
            "FixedChain::inverse_dynamics_batch over 10^4 states",
        ),
        quick,
        1,
        BATCH,
        |_| match chain.inverse_dynamics_batch(&bq, &bqd, &bqdd, &mut btau) {
            Ok(()) => btau.iter().map(|t| t[0]).sum(),
            Err(_) => f64::NAN,
        },
    );
    Ok(())
}

fn main() -> ExitCode {
    match parse_args().and_then(|a| run(&a)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("compare_timing: {e}");
            ExitCode::FAILURE
        }
    }
}
