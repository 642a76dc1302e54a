//! Zero cost, part two: a typed pose/twist chain against the same arithmetic written
//! by hand with raw nalgebra.
//!
//! The chain is a 7-link forward kinematics + forward velocity recursion (the KDL
//! recursion of the seed thesis, §3.3.2): `X_0i = X_0(i-1)·X_(i-1)i` and
//! `v_i = X_i(i-1)·v_(i-1) + vJ_i`, each link with its own marker, so every step is
//! type-checked. Run with `cargo bench --bench typed_vs_raw`; the ratio of the two
//! medians is the cost of the types (expected 1.00 within noise).
#![allow(missing_docs)]

// count_instructions: raw typed

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::{MotionCoords, Pose, PoseCoords, Twist};

semdyn::tags! {
    link L0; link L1; link L2; link L3; link L4; link L5; link L6; link L7;
}

/// Joint data of the chain: the pose of each link in its parent, and each joint twist
/// `Twist(o_i|L_i, L_(i-1), [L_i])` in the child's coordinates.
struct Chain {
    x: [PoseCoords; 7],
    vj: [MotionCoords; 7],
}

fn chain() -> Chain {
    let mut x = [PoseCoords::identity(); 7];
    let mut vj = [MotionCoords::zero(); 7];
    for i in 0..7 {
        let a = 0.3 + 0.1 * i as f64;
        let axis = Vector3::new(a.sin(), a.cos(), 0.5).normalize();
        x[i] = PoseCoords {
            rotation: Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), a),
            translation: Vector3::new(0.1 * a, -0.05, 0.3 - 0.02 * i as f64),
        };
        vj[i] = MotionCoords {
            angular: axis * (0.7 - 0.1 * i as f64),
            linear: Vector3::new(0.0, 0.01 * i as f64, 0.0),
        };
    }
    Chain { x, vj }
}

/// One typed step: the parent's twist moved to the child's origin and axes (T5),
/// composed with the joint twist (T2); and the pose chain (X2).
macro_rules! typed_steps {
    ($c:ident, $x0:ident, $v0:ident; $($i:literal: $p:ident => $n:ident),*) => {{
        let x = $x0;
        let v = $v0;
        $(
            let x_pn = Pose::<$n, $p>::assume_from_raw($c.x[$i]);
            let x = x * x_pn;
            let v: Twist<$n, $n, L0, $n> = v
                .transform_by(&x_pn.inverse())
                .compose(&Twist::<$n, $n, $p, $n>::assume_from_raw($c.vj[$i]));
        )*
        (x, v)
    }};
}

#[inline(never)]
fn typed(c: &Chain) -> (Pose<L7, L0>, Twist<L7, L7, L0, L7>) {
    let x01 = Pose::<L1, L0>::assume_from_raw(c.x[0]);
    let v1 = Twist::<L1, L1, L0, L1>::assume_from_raw(c.vj[0]);
    typed_steps!(c, x01, v1; 1: L1 => L2, 2: L2 => L3, 3: L3 => L4, 4: L4 => L5, 5: L5 => L6, 6: L6 => L7)
}

/// The same arithmetic, written by hand on nalgebra matrices and vectors.
#[inline(never)]
fn raw(c: &Chain) -> ((Matrix3<f64>, Vector3<f64>), (Vector3<f64>, Vector3<f64>)) {
    let mut r = *c.x[0].rotation.matrix();
    let mut p = c.x[0].translation;
    let (mut w, mut v) = (c.vj[0].angular, c.vj[0].linear);
    for i in 1..7 {
        let ri = *c.x[i].rotation.matrix();
        let pi = c.x[i].translation;
        p += r * pi;
        r *= ri;
        // Inverse pose of the child in the parent: R^T, -R^T p.
        let rt = ri.transpose();
        let pt = -(rt * pi);
        let w2 = rt * w;
        let v2 = rt * v + pt.cross(&w2);
        w = w2 + c.vj[i].angular;
        v = v2 + c.vj[i].linear;
    }
    ((r, p), (w, v))
}

fn bench(crit: &mut Criterion) {
    let c = chain();
    // Same numbers, to the bit: the arithmetic is the same.
    let (tx, tv) = typed(&c);
    let ((r, p), (w, v)) = raw(&c);
    assert_eq!(*tx.as_coords().rotation.matrix(), r);
    assert_eq!(tx.as_coords().translation, p);
    assert_eq!(tv.as_coords().angular, w);
    assert_eq!(tv.as_coords().linear, v);

    let mut group = crit.benchmark_group("pose_twist_chain_7");
    let _ = group.bench_function("typed", |b| b.iter(|| typed(black_box(&c))));
    let _ = group.bench_function("raw_nalgebra", |b| b.iter(|| raw(black_box(&c))));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
