//! The untyped twin of `TypedEngine::inverse_dynamics`, shared by
//! `benches/rnea_typed_vs_raw.rs` and `benches/compare/semdyn_timing.rs`: the same
//! raw coordinate kernels the typed operations call, in the same order, with the same
//! allocations, so the pair's time ratio is what the semantic types cost.

use nalgebra::{DVector, Rotation3, Vector3};
use semdyn::dynamics::check::check_state_for_bench;
use semdyn::model::DynamicsView;
use semdyn::semantics::{ForceCoords, MotionCoords, PoseCoords};

/// The untyped twin: the same kernels the typed operations call, in the same order.
pub fn raw_rnea(view: &DynamicsView, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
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
