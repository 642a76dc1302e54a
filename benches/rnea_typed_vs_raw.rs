//! Zero cost, part three: the typed RNEA (`TypedEngine::inverse_dynamics`) against an
//! untyped RNEA of the same arithmetic on the raw coordinate kernels, same
//! allocations, same order of operations, on the youBot store model (5 DoF) and the
//! stripped Panda (7 DoF). The two must be bit-identical (checked before timing).
//! Run: `cargo bench --bench rnea_typed_vs_raw`; instructions per call:
//! `benches/count_instructions.sh rnea_typed_vs_raw`.

// count_instructions: raw typed
// count_instructions filters: rnea_youbot5 rnea_panda7

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{DVector, Rotation3, Vector3};
use semdyn::dynamics::check::{Sampler, StateBounds, check_state_for_bench};
use semdyn::dynamics::{DynamicsEngine, StateError, TypedEngine};
use semdyn::model::DynamicsView;
use semdyn::semantics::{ForceCoords, MotionCoords, PoseCoords};

/// The untyped twin: the same kernels the typed operations call, in the same order.
fn raw_rnea(view: &DynamicsView, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
    check_state_for_bench(view.dof(), &[q, qd, qdd]);
    let bodies = view.bodies();
    let n = bodies.len();
    let mut x_cp: Vec<PoseCoords<f64>> = Vec::with_capacity(n);
    let mut s: Vec<MotionCoords<f64>> = Vec::with_capacity(n);
    x_cp.push(PoseCoords::identity());
    s.push(MotionCoords::zero());
    for (b, qk) in bodies.iter().skip(1).zip(q) {
        let motion = if b.kind.is_rotational() {
            PoseCoords {
                rotation: Rotation3::from_axis_angle(&b.axis, *qk),
                translation: Vector3::zeros(),
            }
        } else {
            PoseCoords {
                rotation: Rotation3::identity(),
                translation: b.axis.into_inner() * *qk,
            }
        };
        x_cp.push(b.x_tree.as_coords().compose(&motion));
        s.push(if b.kind.is_rotational() {
            MotionCoords {
                angular: b.axis.into_inner(),
                linear: Vector3::zeros(),
            }
        } else {
            MotionCoords {
                angular: Vector3::zeros(),
                linear: b.axis.into_inner(),
            }
        });
    }
    let mut v: Vec<MotionCoords<f64>> = Vec::with_capacity(n);
    let mut a: Vec<MotionCoords<f64>> = Vec::with_capacity(n);
    v.push(MotionCoords::zero());
    a.push(MotionCoords {
        angular: Vector3::zeros(),
        linear: -view.gravity,
    });
    for i in 1..n {
        let p = bodies[i].parent.unwrap_or(0);
        let x = x_cp[i].inverse();
        let v_pc = v[p].transform(&x);
        let a_pc = a[p].transform(&x);
        let vj = s[i].scale(qd[i - 1]);
        let aj = s[i].scale(qdd[i - 1]);
        let vi = v_pc.add(&vj);
        let ai = a_pc.add(&aj).add(&v_pc.cross_motion(&vj));
        v.push(vi);
        a.push(ai);
    }
    let net: Vec<ForceCoords<f64>> = bodies
        .iter()
        .zip(v.iter().zip(&a))
        .map(|(b, (vi, ai))| {
            let i = b.inertia.as_coords();
            i.apply(ai).add(&vi.cross_force(&i.apply(vi)))
        })
        .collect();
    let mut children = vec![ForceCoords::zero(); n];
    let mut tau = DVector::zeros(n - 1);
    for i in (1..n).rev() {
        let joint = net[i].sub(&children[i]);
        tau[i - 1] = s[i].dot(&joint);
        let on_parent = joint.neg().transform(&x_cp[i]);
        let p = bodies[i].parent.unwrap_or(0);
        children[p] = children[p].add(&on_parent);
    }
    tau
}

/// The measured typed call, not inlined so that `benches/count_instructions.sh
/// rnea_typed_vs_raw` finds it by name (`rnea_typed_vs_raw::typed`).
#[inline(never)]
fn typed(
    engine: &TypedEngine,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<DVector<f64>, StateError> {
    engine.inverse_dynamics(q, qd, qdd)
}

/// The measured raw call, not inlined, likewise (`rnea_typed_vs_raw::raw`).
#[inline(never)]
fn raw(view: &DynamicsView, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
    raw_rnea(view, q, qd, qdd)
}

fn bench(c: &mut Criterion) {
    for (label, file) in [
        ("youbot5", "models/youbot/store.urdf"),
        ("panda7", "models/panda7.urdf"),
    ] {
        let model = semdyn::formats::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join(file), None)
            .expect("model");
        let engine = TypedEngine::new(&model);
        let view = DynamicsView::new(&model);
        let mut sampler = Sampler::new(11);
        for _ in 0..100 {
            let s = sampler.state(&model, &StateBounds::default());
            let t = engine.inverse_dynamics(&s.q, &s.qd, &s.qdd).expect("state");
            let r = raw_rnea(&view, &s.q, &s.qd, &s.qdd);
            assert_eq!(t, r, "{label}: typed and raw RNEA differ");
        }
        let s = sampler.state(&model, &StateBounds::default());
        let mut group = c.benchmark_group(format!("rnea_{label}"));
        let _ = group.bench_function("typed", |b| {
            b.iter(|| {
                typed(
                    &engine,
                    black_box(&s.q),
                    black_box(&s.qd),
                    black_box(&s.qdd),
                )
            })
        });
        let _ = group.bench_function("raw", |b| {
            b.iter(|| {
                raw(
                    black_box(&view),
                    black_box(&s.q),
                    black_box(&s.qd),
                    black_box(&s.qdd),
                )
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
