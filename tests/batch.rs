//! The runtime engine's batch RNEA (`TypedEngine::inverse_dynamics_batch_in`, four
//! states per SIMD lane group) against its single-state RNEA, state by state, on
//! every shipped model: chains, trees, prismatic joints, mimic joints (which take the
//! single-state path), tilted axes, batches of every remainder; and its refusals.

use std::path::Path;

use semdyn::dynamics::check::Sampler;
use semdyn::dynamics::{BatchError, JointSlice, StateError, TypedEngine};

fn engine(file: &str) -> TypedEngine {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    TypedEngine::new(&semdyn::formats::read(&path, None).expect(file))
}

/// State `k`'s torques by the single-state RNEA (the states stacked, `n` each).
fn single(
    e: &TypedEngine,
    ws: &mut semdyn::dynamics::Workspace,
    (q, qd, qdd): (&[f64], &[f64], &[f64]),
    k: usize,
) -> Vec<f64> {
    let n = e.view().dof();
    let at = k * n..(k + 1) * n;
    e.inverse_dynamics_in(
        ws,
        JointSlice::positions(&q[at.clone()]),
        JointSlice::velocities(&qd[at.clone()]),
        JointSlice::accelerations(&qdd[at]),
    )
    .expect("state")
    .to_vec()
}

/// The batch's torques of the stacked states.
fn batch(
    e: &TypedEngine,
    ws: &mut semdyn::dynamics::Workspace,
    (q, qd, qdd): (&[f64], &[f64], &[f64]),
) -> Result<Vec<f64>, BatchError> {
    let mut tau = vec![f64::NAN; q.len()];
    e.inverse_dynamics_batch_in(
        ws,
        JointSlice::positions(q),
        JointSlice::velocities(qd),
        JointSlice::accelerations(qdd),
        &mut tau,
    )
    .map(|t| t.to_vec())
}

fn draw(rng: &mut Sampler, len: usize, scale: f64) -> Vec<f64> {
    (0..len).map(|_| rng.uniform(-scale, scale)).collect()
}

const MODELS: &[&str] = &[
    "models/youbot/store.urdf",
    "models/youbot/store_gripper.urdf",
    "models/panda7.urdf",
    "models/panda_hand.urdf",
    "models/ur5.urdf",
    "models/kinova6.urdf",
    "models/baxter.urdf",
    "models/synthetic/tree.urdf",
    "models/synthetic/prismatic.urdf",
    "models/synthetic/negative_tilted_axes.urdf",
    "models/synthetic/fixed_rotated.urdf",
    "models/synthetic/inertial_rpy.urdf",
    "models/synthetic/mimic_gripper.urdf",
    "models/synthetic/continuous.urdf",
    "models/synthetic/planar2.urdf",
];

#[test]
fn every_state_of_a_batch_has_its_single_state_torques() {
    let mut rng = Sampler::new(23);
    for file in MODELS {
        let e = engine(file);
        let mut ws = e.workspace();
        let n = e.view().dof();
        for states in [1, 2, 3, 4, 5, 7, 8, 13] {
            let (q, qd, qdd) = (
                draw(&mut rng, states * n, 3.0),
                draw(&mut rng, states * n, 4.0),
                draw(&mut rng, states * n, 10.0),
            );
            let got =
                batch(&e, &mut ws, (&q, &qd, &qdd)).unwrap_or_else(|err| panic!("{file}: {err}"));
            for k in 0..states {
                let one = single(&e, &mut ws, (&q, &qd, &qdd), k);
                for (j, (a, b)) in got[k * n..(k + 1) * n].iter().zip(&one).enumerate() {
                    assert!(
                        (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                        "{file}, {states} states, state {k} joint {j}: batch {a}, single {b}"
                    );
                }
            }
        }
    }
}

#[test]
fn angles_beyond_the_inline_sine_range_are_still_right() {
    let e = engine("models/panda7.urdf");
    let mut ws = e.workspace();
    let q: Vec<f64> = (0..28).map(|k| 1.0e4 + 1.7 * k as f64).collect();
    let (qd, qdd) = (vec![0.5; 28], vec![-1.0; 28]);
    let tau = batch(&e, &mut ws, (&q, &qd, &qdd)).expect("batch");
    for k in 0..4 {
        let one = single(&e, &mut ws, (&q, &qd, &qdd), k);
        for (a, b) in tau[k * 7..(k + 1) * 7].iter().zip(&one) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
        }
    }
}

#[test]
fn a_bad_batch_is_refused_before_anything_is_written() {
    let e = engine("models/youbot/store.urdf");
    let mut ws = e.workspace();
    let (q, qd, qdd) = (vec![0.1; 15], vec![0.0; 15], vec![0.0; 15]);
    let call = |ws: &mut semdyn::dynamics::Workspace, qd: &[f64], tau: &mut [f64]| {
        e.inverse_dynamics_batch_in(
            ws,
            JointSlice::positions(&q),
            JointSlice::velocities(qd),
            JointSlice::accelerations(&qdd),
            tau,
        )
        .map(|t| t.len())
    };
    // Not whole states, or not as many in each.
    let mut short = vec![7.0; 10];
    assert_eq!(
        call(&mut ws, &qd, &mut short),
        Err(BatchError::Lengths {
            q: 15,
            qd: 15,
            qdd: 15,
            tau: 10
        })
    );
    assert!(matches!(
        call(&mut ws, &qd[..14], &mut [0.0; 15]),
        Err(BatchError::Lengths { qd: 14, .. })
    ));
    // A NaN in the third state, joint 2.
    let mut bad = qd.clone();
    bad[12] = f64::NAN;
    let mut untouched = vec![7.0; 15];
    let err = call(&mut ws, &bad, &mut untouched).unwrap_err();
    assert!(
        matches!(
            err,
            BatchError::State {
                state: 2,
                error: StateError::NonFinite { index: 2, .. }
            }
        ),
        "{err}"
    );
    assert!(untouched.iter().all(|&t| t == 7.0), "nothing written");
    // Another model's workspace.
    let other = engine("models/panda7.urdf");
    let mut foreign = other.workspace();
    assert!(matches!(
        call(&mut foreign, &qd, &mut [0.0; 15]),
        Err(BatchError::Workspace(StateError::ForeignWorkspace { .. }))
    ));
    // An empty batch computes nothing and is no error.
    assert_eq!(
        e.inverse_dynamics_batch_in(
            &mut ws,
            JointSlice::positions(&[]),
            JointSlice::velocities(&[]),
            JointSlice::accelerations(&[]),
            &mut [],
        )
        .map(|t| t.len()),
        Ok(0)
    );
}
