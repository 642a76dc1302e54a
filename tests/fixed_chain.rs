//! `FixedChain<N>` against the runtime typed engine: the same steps, so the same
//! numbers (to the bit, checked to ≤ 1e-12 relative at the least), on random states of
//! the youBot, the Panda and synthetic chains; trees and a wrong `N` are refused with
//! the error that says why.

use std::path::Path;

use semdyn::dynamics::ChainError;
use semdyn::dynamics::check::Sampler;
use semdyn::dynamics::fixed::FixedChain;
use semdyn::dynamics::{DynamicsEngine, JointSlice, StateError, TypedEngine};
use semdyn::model::{DynamicsView, Model};

#[path = "support/massless_subtree.rs"]
mod massless_subtree;

fn model(file: &str) -> Model {
    semdyn::formats::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join(file), None).expect(file)
}

fn array<const N: usize>(rng: &mut Sampler, scale: f64) -> [f64; N] {
    core::array::from_fn(|_| rng.uniform(-scale, scale))
}

/// `got` equals `want` to ≤ 1e-12 relative to the largest torque (floored at 1).
fn close(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len());
    let scale = want.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-12 * scale,
            "{what}: τ{} = {g} vs {w}",
            k + 1
        );
    }
}

/// Random states: the fixed chain and the runtime engine agree on τ, g and C·q̇.
/// Returns how many of the compared vectors were bit-identical.
fn agrees<const N: usize>(file: &str, seed: u64) -> (usize, usize) {
    let m = model(file);
    let chain = FixedChain::<N>::new(&m).expect(file);
    let from_view = FixedChain::<N>::from_view(&DynamicsView::new(&m)).expect(file);
    let engine = TypedEngine::new(&m);
    let mut rng = Sampler::new(seed);
    let (mut same, mut total) = (0, 0);
    for _ in 0..200 {
        let (q, qd, qdd) = (
            array::<N>(&mut rng, 3.0),
            array::<N>(&mut rng, 4.0),
            array::<N>(&mut rng, 10.0),
        );
        // The same numbers as the runtime engine takes them.
        let (q_s, qd_s, qdd_s) = (
            JointSlice::positions(&q),
            JointSlice::velocities(&qd),
            JointSlice::accelerations(&qdd),
        );
        let pairs = [
            (
                chain.inverse_dynamics(&q, &qd, &qdd).expect("state"),
                engine.inverse_dynamics(q_s, qd_s, qdd_s).expect("state"),
            ),
            (
                chain.gravity(&q).expect("state"),
                engine.gravity(q_s).expect("state"),
            ),
            (
                chain.coriolis(&q, &qd).expect("state"),
                engine.coriolis(q_s, qd_s).expect("state"),
            ),
        ];
        for (got, want) in &pairs {
            close(got, want.as_slice(), file);
            total += 1;
            if got.as_slice() == want.as_slice() {
                same += 1;
            }
        }
        assert_eq!(
            from_view.inverse_dynamics(&q, &qd, &qdd),
            chain.inverse_dynamics(&q, &qd, &qdd)
        );
        // M(q): the runtime CRBA's steps on arrays, so the same numbers.
        let m_chain = chain.mass_matrix(&q).expect("state");
        let m_engine = engine.mass_matrix(q_s).expect("state");
        for (i, row) in m_chain.iter().enumerate() {
            let want: Vec<f64> = (0..N).map(|j| m_engine[(i, j)]).collect();
            close(row, &want, &format!("{file}: M row {i}"));
            total += 1;
            if row.as_slice() == want.as_slice() {
                same += 1;
            }
        }
        // FD: CRBA + Cholesky here, the ABA there: another algorithm, so agreement
        // to rounding (relative to the largest q̈), and back through the RNEA.
        let tau = chain.inverse_dynamics(&q, &qd, &qdd).expect("state");
        let a = chain.forward_dynamics(&q, &qd, &tau).expect("state");
        let aba = engine
            .forward_dynamics(q_s, qd_s, JointSlice::torques(&tau))
            .expect("state");
        let scale = aba.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for k in 0..N {
            assert!(
                (a[k] - aba[k]).abs() <= 1e-9 * scale && (a[k] - qdd[k]).abs() <= 1e-9 * scale,
                "{file}: q̈{} = {} (CRBA+Cholesky) vs {} (ABA) vs {} (the state)",
                k + 1,
                a[k],
                aba[k],
                qdd[k]
            );
        }
    }
    (same, total)
}

#[test]
fn youbot5_matches_the_typed_engine_to_the_bit() {
    for file in [
        "models/youbot/store.urdf",
        "models/youbot/store_gripper.urdf",
    ] {
        let (same, total) = agrees::<5>(file, 1);
        assert_eq!(same, total, "{file}: {same} of {total} bit-identical");
    }
}

#[test]
fn panda7_matches_the_typed_engine_to_the_bit() {
    let (same, total) = agrees::<7>("models/panda7.urdf", 2);
    assert_eq!(same, total, "{same} of {total} bit-identical");
}

#[test]
fn synthetic_chains_match_the_typed_engine_to_the_bit() {
    // Fixed joints merged (palm, massless tip, rotated fixed joints), prismatic
    // joints, skewed and negative axes.
    let results = [
        agrees::<5>("models/synthetic/youbot5.urdf", 3),
        agrees::<4>("models/synthetic/prismatic.urdf", 4),
        agrees::<4>("models/synthetic/negative_tilted_axes.urdf", 5),
        agrees::<3>("models/synthetic/equivalent/arm3.urdf", 6),
        agrees::<2>("models/synthetic/fixed_rotated.urdf", 7),
    ];
    for (same, total) in results {
        assert_eq!(same, total);
    }
}

#[test]
fn a_tree_is_refused_naming_the_joint_that_branches() {
    let m = model("models/synthetic/tree.urdf");
    let err = FixedChain::<5>::new(&m).unwrap_err();
    let ChainError::NotSerial {
        body,
        joint,
        link,
        parent,
        previous,
        ..
    } = &err
    else {
        panic!("{err:?}");
    };
    // Bodies in breadth-first order: torso, left_upper, right_upper, ...; the right
    // shoulder hangs from the torso, not from the left upper arm before it.
    assert_eq!((link.as_str(), parent.as_str()), ("right_upper", "torso"));
    assert_eq!(previous, "left_upper");
    assert_eq!(joint.as_deref(), Some("right_shoulder"));
    assert_eq!(*body, 3);
    let text = err.to_string();
    assert!(
        text.contains("joint `right_shoulder`") && text.contains("`torso`"),
        "{text}"
    );
    // From a view alone there are no joint names; the links still say where.
    let from_view = FixedChain::<5>::from_view(&DynamicsView::new(&m)).unwrap_err();
    assert!(
        matches!(&from_view, ChainError::NotSerial { joint: None, link, .. } if link == "right_upper"),
        "{from_view:?}"
    );
    // A tree is refused whatever N is.
    assert!(matches!(
        FixedChain::<3>::new(&m),
        Err(ChainError::NotSerial { .. })
    ));
}

#[test]
fn a_wrong_n_is_refused_with_both_numbers() {
    let m = model("models/panda7.urdf");
    let err = FixedChain::<5>::new(&m).unwrap_err();
    assert_eq!(
        err,
        ChainError::Dof {
            expected: 5,
            found: 7
        }
    );
    let text = err.to_string();
    assert!(
        text.contains('7') && text.contains("FixedChain<5>"),
        "{text}"
    );
    assert_eq!(
        FixedChain::<6>::new(&model("models/youbot/store.urdf")).unwrap_err(),
        ChainError::Dof {
            expected: 6,
            found: 5
        }
    );
    assert!(FixedChain::<7>::new(&m).is_ok());
    assert_eq!(FixedChain::<7>::DOF, 7);
}

#[test]
fn non_finite_inputs_are_errors() {
    let chain = FixedChain::<5>::new(&model("models/youbot/store.urdf")).expect("chain");
    let nan = [0.0, 0.0, f64::NAN, 0.0, 0.0];
    assert!(matches!(
        chain.inverse_dynamics(&[0.0; 5], &nan, &[0.0; 5]),
        Err(StateError::NonFinite { index: 2, .. })
    ));
    assert!(matches!(
        chain.gravity(&[f64::INFINITY, 0.0, 0.0, 0.0, 0.0]),
        Err(StateError::NonFinite { index: 0, .. })
    ));
    assert!(matches!(
        chain.coriolis(&[0.0; 5], &[0.0, 0.0, 0.0, 0.0, f64::NEG_INFINITY]),
        Err(StateError::NonFinite { index: 4, .. })
    ));
    assert!(matches!(
        chain.mass_matrix(&[0.0, f64::NAN, 0.0, 0.0, 0.0]),
        Err(StateError::NonFinite { index: 1, .. })
    ));
    assert!(matches!(
        chain.forward_dynamics(&[0.0; 5], &[0.0; 5], &[0.0, 0.0, 0.0, f64::NAN, 0.0]),
        Err(StateError::NonFinite { index: 3, .. })
    ));
}

#[test]
fn a_massless_moving_link_makes_forward_dynamics_an_error_not_a_number() {
    // Link 2 and everything after it without mass: M(q) is singular.
    let m = massless_subtree::model();
    let chain = FixedChain::<2>::new(&m).expect("chain");
    let state = ([0.1, 0.2], [0.0; 2], [0.0, 0.5]);
    // As the runtime engine's ABA: an error naming a joint, never a NaN returned.
    assert!(matches!(
        chain.forward_dynamics(&state.0, &state.1, &state.2),
        Err(StateError::NotPositiveDefinite { .. })
    ));
    assert!(matches!(
        TypedEngine::new(&m).forward_dynamics(
            JointSlice::positions(&state.0),
            JointSlice::velocities(&state.1),
            JointSlice::torques(&state.2)
        ),
        Err(StateError::NotPositiveDefinite { .. })
    ));
    let featherstone = semdyn::conventions::featherstone::FeatherstoneEngine::new(&m)
        .expect("a Featherstone model");
    assert!(matches!(
        featherstone.forward_dynamics(
            JointSlice::positions(&state.0),
            JointSlice::velocities(&state.1),
            JointSlice::torques(&state.2)
        ),
        Err(StateError::NotPositiveDefinite { .. })
    ));
}

#[test]
fn a_batch_gives_each_state_its_own_torques() {
    use semdyn::dynamics::BatchError;
    // The batch's lane group.
    const LANES: usize = 4;
    let chain = FixedChain::<7>::new(&model("models/panda7.urdf")).expect("chain");
    let mut rng = Sampler::new(9);
    // Whole lanes and a remainder.
    let n = 3 * LANES + 5;
    let q: Vec<[f64; 7]> = (0..n).map(|_| array(&mut rng, 3.0)).collect();
    let qd: Vec<[f64; 7]> = (0..n).map(|_| array(&mut rng, 4.0)).collect();
    let qdd: Vec<[f64; 7]> = (0..n).map(|_| array(&mut rng, 10.0)).collect();
    let mut tau = vec![[f64::NAN; 7]; n];
    chain
        .inverse_dynamics_batch(&q, &qd, &qdd, &mut tau)
        .expect("batch");
    for k in 0..n {
        let one = chain
            .inverse_dynamics(&q[k], &qd[k], &qdd[k])
            .expect("state");
        // To rounding: the lanes compute in the joint frames, with fused multiply-adds.
        for j in 0..7 {
            assert!(
                (tau[k][j] - one[j]).abs() <= 1e-12 * one[j].abs().max(1.0),
                "state {k} joint {j}: {} vs {}",
                tau[k][j],
                one[j]
            );
        }
    }
    // Bad input: nothing computed, the error says what and where.
    let mut short = vec![[0.0; 7]; n - 1];
    assert_eq!(
        chain.inverse_dynamics_batch(&q, &qd, &qdd, &mut short),
        Err(BatchError::Lengths {
            q: n,
            qd: n,
            qdd: n,
            tau: n - 1
        })
    );
    let mut bad = qd.clone();
    bad[LANES + 2][4] = f64::INFINITY;
    let mut untouched = vec![[1.5; 7]; n];
    let e = chain
        .inverse_dynamics_batch(&q, &bad, &qdd, &mut untouched)
        .unwrap_err();
    assert!(
        matches!(
            e,
            BatchError::State {
                state,
                error: StateError::NonFinite { index: 4, .. }
            } if state == LANES + 2
        ),
        "{e}"
    );
    assert!(untouched.iter().all(|t| *t == [1.5; 7]), "nothing written");
    assert!(
        e.to_string().starts_with(&format!("state {}: ", LANES + 2)),
        "{e}"
    );
}

#[test]
fn a_chain_without_joints_gives_empty_results() {
    // Only a fixed joint: no degree of freedom, so every result is empty, not a panic.
    let m = semdyn::formats::urdf::read(
        r#"<robot name="r"><link name="base"/><link name="tool">
          <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
          <joint name="weld" type="fixed"><parent link="base"/><child link="tool"/></joint></robot>"#,
    )
    .expect("model");
    let chain = FixedChain::<0>::new(&m).expect("a chain of no joints");
    assert_eq!(chain.inverse_dynamics(&[], &[], &[]), Ok([]));
    assert_eq!(chain.gravity(&[]), Ok([]));
    assert_eq!(chain.mass_matrix(&[]), Ok([]));
    assert_eq!(chain.forward_dynamics(&[], &[], &[]), Ok([]));
    let mut tau = vec![[0.0; 0]; 9];
    assert_eq!(
        chain.inverse_dynamics_batch(&[[]; 9], &[[]; 9], &[[]; 9], &mut tau),
        Ok(())
    );
}
