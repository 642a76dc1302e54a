//! Inverse dynamics over a batch of states, four at a time in SIMD lanes: the RNEA
//! of one tree ([`BatchJoint`]s) with every quantity a [`V3`] of four states
//! (structure of arrays), so that each arithmetic instruction serves four states.
//! [`TypedEngine::inverse_dynamics_batch`](super::TypedEngine::inverse_dynamics_batch)
//! and [`FixedChain::inverse_dynamics_batch`](super::FixedChain::inverse_dynamics_batch)
//! run it.
//!
//! # The joint frames
//!
//! Each body is computed in its *joint frame*: the body frame turned about its origin
//! so that the joint axis is `+z` (`Q_c`, with `Q_c·e_z = a`). A body's pose in its
//! parent's joint frame is then `Q_pᵀ·E₀·Q_c·R_z(q)` about the origin
//! `Q_pᵀ·r` (`E₀`, `r` the tree transform), its inertia `Q_cᵀ·I·Q_c`, and the joint
//! torque the `z` moment (revolute) or force (prismatic) of the joint wrench: the
//! same physics in other coordinates, so a joint's rotation is two columns of
//! `sin q`, `cos q` and its motion subspace `e_z`, and the joint steps lose their
//! products with `a`. An axis along `±e_x`, `±e_y` or `±e_z` gets a signed
//! permutation, exact.
//!
//! # What is checked
//!
//! This kernel is written on raw coordinates in those frames, not with the typed
//! relations of [`rnea`](super::rnea): it is the typed engine's RNEA rearranged for
//! lanes, and its results are held to the typed engine's on every shipped model, on
//! trees and on prismatic joints (the tests below, and `tests/batch.rs`), to rounding
//! (`1e-12` relative); with fused multiply-adds they differ from the single-state
//! call in the last bits.
//!
//! The instructions are chosen when the batch starts: AVX2 with FMA where the
//! processor has them (detected at run time, so the library needs no
//! `-C target-cpu`), the compiler's portable vectors otherwise.

use nalgebra::{Matrix3, Vector3};

use super::engine::check_state;
use super::error::BatchError;
use super::lane::{F4, V3, WIDTH};
use crate::model::DynamicsView;
use crate::semantics::trig::{FAST_RANGE, in_range_lanes, sin_cos_f64};

/// One joint in its joint frame: see the [module docs](self).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BatchJoint {
    /// The joint of the parent body (`None`: the parent is the fixed root).
    parent: Option<usize>,
    /// The columns of `E = Q_pᵀ·E₀·Q_c`, the body's joint frame at `q = 0` in the
    /// parent's joint frame.
    e: [Vector3<f64>; 3],
    /// The body origin in the parent's joint frame.
    r: Vector3<f64>,
    /// A prismatic joint (slides along `e_z`) rather than a revolute one.
    prismatic: bool,
    /// The mass.
    mass: f64,
    /// The first moment `m·c` in the joint frame.
    h: Vector3<f64>,
    /// The rotational inertia about the origin in the joint frame: `xx, yy, zz, xy,
    /// xz, yz`.
    i: [f64; 6],
}

/// `Q` with `Q·e_z = a` (a unit vector): a signed permutation for an axis along a
/// coordinate axis, so that its products are exact.
fn joint_frame(a: &Vector3<f64>) -> Matrix3<f64> {
    let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
    let columns =
        |c0: Vector3<f64>, c1: Vector3<f64>, c2: Vector3<f64>| Matrix3::from_columns(&[c0, c1, c2]);
    match [a.x, a.y, a.z] {
        [0.0, 0.0, 1.0] => Matrix3::identity(),
        [0.0, 0.0, -1.0] => columns(x, -y, -z),
        [1.0, 0.0, 0.0] => columns(y, z, x),
        [-1.0, 0.0, 0.0] => columns(z, y, -x),
        [0.0, 1.0, 0.0] => columns(z, x, y),
        [0.0, -1.0, 0.0] => columns(x, z, -y),
        _ => {
            // The coordinate axis least along `a`, made orthogonal to it.
            let k = a.iamin();
            let helper = Vector3::ith(k, 1.0);
            let c0 = (helper - a * a.dot(&helper)).normalize();
            columns(c0, a.cross(&c0), *a)
        }
    }
}

/// The joints of `view` in their joint frames, or `None` when some joint is a mimic
/// (the batch then takes the single-state path, which knows the coupling).
pub(crate) fn compile(view: &DynamicsView) -> Option<Vec<BatchJoint>> {
    if !view.coupling().is_identity() {
        return None;
    }
    let bodies = view.bodies();
    let frames: Vec<Matrix3<f64>> = bodies
        .iter()
        .map(|b| match b.parent {
            None => Matrix3::identity(),
            Some(_) => joint_frame(&b.axis),
        })
        .collect();
    let joints = bodies[1..]
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let parent_body = b.parent.unwrap_or(0);
            let (qp, qc) = (frames[parent_body].transpose(), frames[k + 1]);
            let x = b.x_tree_coords();
            let e = qp * x.rotation.matrix() * qc;
            let inertia = b.inertia_coords();
            let io = qc.transpose() * inertia.rotational * qc;
            BatchJoint {
                parent: parent_body.checked_sub(1),
                e: [e.column(0).into(), e.column(1).into(), e.column(2).into()],
                r: qp * x.translation,
                prismatic: !b.kind.is_rotational(),
                mass: inertia.mass,
                h: qc.transpose() * inertia.first_moment,
                i: [
                    io[(0, 0)],
                    io[(1, 1)],
                    io[(2, 2)],
                    io[(0, 1)],
                    io[(0, 2)],
                    io[(1, 2)],
                ],
            }
        })
        .collect();
    Some(joints)
}

/// One body's values for the four states of a group: its rotation's first two
/// columns (the third is `E`'s), its origin in the parent's joint frame, its twist and
/// spatial acceleration (angular, linear) relative to the world in its joint frame, and
/// the wrench its joint transmits (its resultant, then its children's added).
#[derive(Clone, Copy, Debug)]
pub(crate) struct BodyLanes {
    c0: V3,
    c1: V3,
    p: V3,
    w: V3,
    v: V3,
    alpha: V3,
    a: V3,
    n: V3,
    f: V3,
}

impl BodyLanes {
    /// Every value zero: the scratch before a group writes it.
    pub(crate) const ZERO: BodyLanes = BodyLanes {
        c0: V3::ZERO,
        c1: V3::ZERO,
        p: V3::ZERO,
        w: V3::ZERO,
        v: V3::ZERO,
        alpha: V3::ZERO,
        a: V3::ZERO,
        n: V3::ZERO,
        f: V3::ZERO,
    };
}

/// The checks of a batch call: the slices hold whole states of `dof` values, as many
/// in each, and every value is finite (else the first state that is not is named).
pub(crate) fn check_batch(
    dof: usize,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau: &[f64],
) -> Result<usize, BatchError> {
    // A model of no joint takes only empty batches (of no state).
    let states = |v: &[f64]| v.len().checked_div(dof).unwrap_or(0);
    let whole = |v: &[f64]| {
        if dof == 0 {
            v.is_empty()
        } else {
            v.len().is_multiple_of(dof)
        }
    };
    let count = states(q);
    if ![q, qd, qdd, tau]
        .iter()
        .all(|v| whole(v) && states(v) == count)
    {
        return Err(BatchError::Lengths {
            q: q.len(),
            qd: qd.len(),
            qdd: qdd.len(),
            tau: tau.len(),
        });
    }
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !(finite(q) && finite(qd) && finite(qdd)) {
        for k in 0..count {
            let at = k * dof..(k + 1) * dof;
            check_state(dof, &[&q[at.clone()], &qd[at.clone()], &qdd[at]])
                .map_err(|error| BatchError::State { state: k, error })?;
        }
    }
    Ok(count)
}

/// The states of a batch call, stacked (`dof` values each), checked by
/// [`check_batch`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct States<'a> {
    /// The positions.
    pub(crate) q: &'a [f64],
    /// The rates.
    pub(crate) qd: &'a [f64],
    /// The accelerations.
    pub(crate) qdd: &'a [f64],
}

/// `τ` of every state into `tau` (stacked as the states are); `scratch` has one entry
/// per joint.
pub(crate) fn inverse_dynamics(
    joints: &[BatchJoint],
    gravity: &Vector3<f64>,
    scratch: &mut [BodyLanes],
    states: States<'_>,
    tau: &mut [f64],
) {
    debug_assert_eq!(scratch.len(), joints.len());
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        #[allow(unsafe_code)]
        // SAFETY: the processor has AVX2 and FMA, detected just above: the only
        // requirement of calling a function compiled for them.
        unsafe {
            inverse_dynamics_avx2(joints, gravity, scratch, states, tau)
        };
        return;
    }
    inverse_dynamics_with::<false>(joints, gravity, scratch, states, tau);
}

/// [`inverse_dynamics_with`] compiled for AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn inverse_dynamics_avx2(
    joints: &[BatchJoint],
    gravity: &Vector3<f64>,
    scratch: &mut [BodyLanes],
    states: States<'_>,
    tau: &mut [f64],
) {
    inverse_dynamics_with::<true>(joints, gravity, scratch, states, tau);
}

/// The batch in groups of four states; the last group, if short, padded with the
/// batch's last state (the padding lanes' results are not written).
#[inline(always)]
fn inverse_dynamics_with<const FUSED: bool>(
    joints: &[BatchJoint],
    gravity: &Vector3<f64>,
    scratch: &mut [BodyLanes],
    States { q, qd, qdd }: States<'_>,
    tau: &mut [f64],
) {
    let n = joints.len();
    if n == 0 {
        return;
    }
    let count = q.len() / n;
    let mut start = 0;
    while start < count {
        let lane = |l: usize| (start + l).min(count - 1) * n;
        let base: [usize; WIDTH] = [lane(0), lane(1), lane(2), lane(3)];
        group::<FUSED>(joints, gravity, scratch, base, q, qd, qdd);
        let valid = (count - start).min(WIDTH);
        for (k, body) in scratch.iter().enumerate() {
            let t = if joints[k].prismatic {
                body.f.z
            } else {
                body.n.z
            };
            for l in 0..valid {
                tau[base[l] + k] = t.0[l];
            }
        }
        start += WIDTH;
    }
}

/// Four values of joint `k`, one per state of the group (`base[l]`: where lane
/// `l`'s state starts).
#[inline(always)]
fn gather(v: &[f64], base: [usize; WIDTH], k: usize) -> F4 {
    F4([
        v[base[0] + k],
        v[base[1] + k],
        v[base[2] + k],
        v[base[3] + k],
    ])
}

/// The sines and cosines of four angles: the inline polynomials of
/// [`trig`](crate::semantics::trig), the library's for an angle beyond their range.
#[inline(always)]
fn sin_cos(q: F4) -> (F4, F4) {
    if q.0.iter().all(|x| x.abs() <= FAST_RANGE) {
        let (s, c) = in_range_lanes(q.0);
        return (F4(s), F4(c));
    }
    let (mut s, mut c) = ([0.0; WIDTH], [0.0; WIDTH]);
    for l in 0..WIDTH {
        (s[l], c[l]) = sin_cos_f64(q.0[l]);
    }
    (F4(s), F4(c))
}

/// `Rᵀ·x` for the rotation of columns `c0, c1, c2`.
#[inline(always)]
fn inverse_rotate<const FUSED: bool>(c0: &V3, c1: &V3, c2: &V3, x: &V3) -> V3 {
    V3 {
        x: c0.dot::<FUSED>(x),
        y: c1.dot::<FUSED>(x),
        z: c2.dot::<FUSED>(x),
    }
}

/// `R·x` for the rotation of columns `c0, c1, c2`.
#[inline(always)]
fn rotate<const FUSED: bool>(c0: &V3, c1: &V3, c2: &V3, x: &V3) -> V3 {
    c2.scale_add::<FUSED>(x.z, &c1.scale_add::<FUSED>(x.y, &c0.scale(x.x)))
}

/// The RNEA of one group of four states, its results left in `scratch` (each body's
/// joint wrench in `n`, `f`).
#[inline(always)]
fn group<const FUSED: bool>(
    joints: &[BatchJoint],
    gravity: &Vector3<f64>,
    scratch: &mut [BodyLanes],
    base: [usize; WIDTH],
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) {
    // The fixed root accelerates at −g (gravity as a base acceleration), at rest.
    let up = V3::splat(&-gravity);
    for k in 0..joints.len() {
        let j = &joints[k];
        let (qk, qdk, qddk) = (
            gather(q, base, k),
            gather(qd, base, k),
            gather(qdd, base, k),
        );
        let e = [V3::splat(&j.e[0]), V3::splat(&j.e[1]), V3::splat(&j.e[2])];
        let r = V3::splat(&j.r);
        let (c0, c1, p) = if j.prismatic {
            (e[0], e[1], e[2].scale_add::<FUSED>(qk, &r))
        } else {
            let (s, c) = sin_cos(qk);
            // E·R_z(q): the first two columns turned by q, the third E's.
            (
                e[1].scale_add::<FUSED>(s, &e[0].scale(c)),
                e[0].scale_add::<FUSED>(-s, &e[1].scale(c)),
                r,
            )
        };
        let c2 = e[2];
        // The parent's twist and acceleration carried to this body's origin, in its
        // joint frame.
        let (mut w, mut v, mut alpha, mut a) = match j.parent {
            None => (
                V3::ZERO,
                V3::ZERO,
                V3::ZERO,
                inverse_rotate::<FUSED>(&c0, &c1, &c2, &up),
            ),
            Some(pk) => {
                let b = &scratch[pk];
                (
                    inverse_rotate::<FUSED>(&c0, &c1, &c2, &b.w),
                    inverse_rotate::<FUSED>(&c0, &c1, &c2, &(b.v + b.w.cross(&p))),
                    inverse_rotate::<FUSED>(&c0, &c1, &c2, &b.alpha),
                    inverse_rotate::<FUSED>(&c0, &c1, &c2, &(b.a + b.alpha.cross(&p))),
                )
            }
        };
        // The joint's motion S·q̇, S·q̈ and the product v × S·q̇, with S = e_z (angular
        // for a revolute joint, linear for a prismatic one).
        if j.prismatic {
            a.x = w.y.mul_add::<FUSED>(qdk, a.x);
            a.y = (-w.x).mul_add::<FUSED>(qdk, a.y);
            a.z += qddk;
            v.z += qdk;
        } else {
            alpha.x = w.y.mul_add::<FUSED>(qdk, alpha.x);
            alpha.y = (-w.x).mul_add::<FUSED>(qdk, alpha.y);
            alpha.z += qddk;
            a.x = v.y.mul_add::<FUSED>(qdk, a.x);
            a.y = (-v.x).mul_add::<FUSED>(qdk, a.y);
            w.z += qdk;
        }
        // Newton-Euler: I·a + v ×* I·v, about the origin.
        let (iv_n, iv_f) = apply_inertia::<FUSED>(j, &w, &v);
        let (ia_n, ia_f) = apply_inertia::<FUSED>(j, &alpha, &a);
        let n = ia_n + w.cross(&iv_n) + v.cross(&iv_f);
        let f = ia_f + w.cross(&iv_f);
        scratch[k] = BodyLanes {
            c0,
            c1,
            p,
            w,
            v,
            alpha,
            a,
            n,
            f,
        };
    }
    // Back in: each joint's wrench carried to its parent's origin, in its joint frame.
    for k in (0..joints.len()).rev() {
        let Some(pk) = joints[k].parent else {
            continue;
        };
        let b = &scratch[k];
        let c2 = V3::splat(&joints[k].e[2]);
        let f = rotate::<FUSED>(&b.c0, &b.c1, &c2, &b.f);
        let n = rotate::<FUSED>(&b.c0, &b.c1, &c2, &b.n) + b.p.cross(&f);
        let parent = &mut scratch[pk];
        parent.n += n;
        parent.f += f;
    }
}

/// `I·(ω, v)` = `(I_o·ω + h × v, m·v − h × ω)`.
#[inline(always)]
fn apply_inertia<const FUSED: bool>(j: &BatchJoint, w: &V3, v: &V3) -> (V3, V3) {
    let [xx, yy, zz, xy, xz, yz] = j.i.map(F4::splat);
    let h = V3::splat(&j.h);
    let m = F4::splat(j.mass);
    let io_w = V3 {
        x: xz.mul_add::<FUSED>(w.z, xy.mul_add::<FUSED>(w.y, xx * w.x)),
        y: yz.mul_add::<FUSED>(w.z, yy.mul_add::<FUSED>(w.y, xy * w.x)),
        z: zz.mul_add::<FUSED>(w.z, yz.mul_add::<FUSED>(w.y, xz * w.x)),
    };
    (io_w + h.cross(v), v.scale(m) - h.cross(w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::check::Sampler;

    #[test]
    fn the_portable_and_the_fused_arithmetic_agree() {
        // Whichever the processor takes, the other is held to it (the engines'
        // results are checked against the single-state RNEA in tests/batch.rs).
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/baxter.urdf");
        let model = crate::formats::read(std::path::Path::new(path), None).expect("baxter");
        let view = DynamicsView::new(&model);
        let joints = compile(&view).expect("no mimic joint");
        let n = joints.len();
        let mut rng = Sampler::new(5);
        let mut draw =
            |scale: f64| -> Vec<f64> { (0..7 * n).map(|_| rng.uniform(-scale, scale)).collect() };
        let (q, qd, qdd) = (draw(3.0), draw(4.0), draw(10.0));
        let mut scratch = vec![BodyLanes::ZERO; n];
        let (mut plain, mut fused) = (vec![0.0; 7 * n], vec![0.0; 7 * n]);
        let states = States {
            q: &q,
            qd: &qd,
            qdd: &qdd,
        };
        inverse_dynamics_with::<false>(&joints, &view.gravity, &mut scratch, states, &mut plain);
        inverse_dynamics_with::<true>(&joints, &view.gravity, &mut scratch, states, &mut fused);
        for (a, b) in plain.iter().zip(&fused) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    #[test]
    fn a_joint_frame_turns_e_z_onto_the_axis() {
        let mut rng = Sampler::new(3);
        let mut axes: Vec<Vector3<f64>> = vec![
            Vector3::x(),
            -Vector3::x(),
            Vector3::y(),
            -Vector3::y(),
            Vector3::z(),
            -Vector3::z(),
        ];
        for _ in 0..100 {
            let v = Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            );
            axes.push(v.normalize());
        }
        for (k, a) in axes.iter().enumerate() {
            let q = joint_frame(a);
            assert!((q * Vector3::z() - a).norm() < 1e-15, "{a:?}");
            assert!((q.transpose() * q - Matrix3::identity()).norm() < 1e-15);
            assert!((q.determinant() - 1.0).abs() < 1e-15);
            if k < 6 {
                // A signed permutation: every entry exact.
                assert!(q.iter().all(|x| [0.0, 1.0, -1.0].contains(x)));
            }
        }
    }
}
