//! Gravity compensation over the in-process emulated arm (ethercrab, the joint
//! firmware models, the plant), behind the safety layer: 60 s of virtual time in the
//! candle pose and five other poses, the controller's model equal to the plant's.
//! The drift stays below 1 mrad on every joint.

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};

#[path = "support/simulated_arm.rs"]
mod simulated_arm;
use semdyn::control::gravcomp::{
    GravityCompensation, ModelAngles, RunOptions, RunReport, run_with,
};
use semdyn::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use semdyn::model::Model;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, ArmFault, YoubotArm};
use semdyn::verify::{Verified, VerifyOptions, verify};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::reference::store_model;
use semdyn::youbot::{ArmJoint, RawAngles};

/// `model` through the verifier (a few states: the full check is `semdyn check`'s).
fn verified(model: Model) -> Verified<Model> {
    verify(model, &VerifyOptions::default().states(50), |_| ()).expect("verified")
}

/// Raw poses: the candle and five others, as offsets from it \[rad\].
const POSES: [[f64; 5]; 6] = [
    [0.0; 5],
    [0.0, 0.5, 0.0, 0.0, 0.0],
    [0.0, -0.5, 0.5, 0.0, 0.0],
    [0.5, 0.3, -0.6, 0.4, 0.0],
    [0.0, 0.6, -1.0, 0.8, 0.5],
    [-0.8, -0.4, 0.3, -0.5, -0.5],
];

/// The commutated arm (firmware 2.00) at `pose`, offsets from the candle in raw
/// angles.
fn lean_or(pose: [f64; 5]) -> ArmConfig {
    let candle = RawAngles::candle(&CandleOffsets::quick_reference());
    let q = core::array::from_fn(|k| candle.as_array()[k] + pose[k]);
    ArmConfig::new(JointFirmware::V2_00)
        .pose(RawAngles::try_new(q).expect("pose"))
        .initialized()
}

/// The arm brought up and behind the safety layer (the "existing" torque limits),
/// with the simulation.
fn guarded(
    config: ArmConfig,
    options: BringUpOptions,
) -> (
    SafetyLayer<EthercatArm<InProcess<YoubotArm>>>,
    Arc<Mutex<YoubotArm>>,
) {
    let (arm, sim) = simulated_arm::bring_up(config, options);
    let layer =
        SafetyLayer::new(arm, SafetyLimits::youbot(TorqueLimitSet::Existing)).expect("layer");
    (layer, sim)
}

/// A run and the plant's own g(q) at its end (what holding really takes).
fn hold(
    pose: [f64; 5],
    plant: Option<Model>,
    controller: &Verified<Model>,
    seconds: usize,
) -> RunReport {
    hold_with_true_gravity(pose, plant, (controller, ModelAngles::Store), seconds, None).0
}

fn hold_with_true_gravity(
    pose: [f64; 5],
    plant: Option<Model>,
    (controller, angles): (&Verified<Model>, ModelAngles),
    seconds: usize,
    inject: Option<(ArmFault, usize)>,
) -> (RunReport, [f64; 5]) {
    let offsets = CandleOffsets::quick_reference();
    let mut config = lean_or(pose);
    config.model = plant;
    let (mut layer, sim) = guarded(config, simulated_arm::generous());
    let mut gc = GravityCompensation::with_angles(controller, angles, offsets).expect("controller");
    let report = run_with(
        &mut layer,
        &mut gc,
        &RunOptions::free_running(seconds * 1000),
        &AtomicBool::new(false),
        |k| {
            if let Some((fault, at)) = inject
                && k == at
            {
                fault
                    .inject(&mut sim.lock().expect("sim"), ArmJoint::J3)
                    .expect("inject");
            }
        },
    );
    let g = sim
        .lock()
        .expect("sim")
        .plant()
        .lock()
        .expect("plant")
        .gravity()
        .expect("g");
    (report, g)
}

/// The committed report `reports/<file>` (written by `semdyn gravcomp`, its command
/// line inside) says what this run says: the same cycles, fault and per-joint rows
/// (the cycle times are the machine's and are not compared).
fn assert_as_committed(run: &RunReport, file: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("reports")
        .join(file);
    let committed = std::fs::read_to_string(&path).expect("the committed report");
    let fresh = run.to_markdown("");
    let facts = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.contains(" cycles") || l.starts_with("| J"))
            .take(6)
            .map(str::to_string)
            .collect()
    };
    assert_eq!(
        facts(&committed),
        facts(&fresh),
        "{} is out of date: rerun the command in it",
        path.display()
    );
}

#[test]
fn a_fault_injected_mid_run_is_reported_as_committed() {
    let store = verified(store_model().expect("store model"));
    let (r, _) = hold_with_true_gravity(
        POSES[1],
        None,
        (&store, ModelAngles::Store),
        60,
        Some((ArmFault::EncoderJump, 30_000)),
    );
    assert_eq!(r.cycles, 30_001, "{:?}", r.fault);
    assert_as_committed(&r, "gravcomp-lean-encoder-jump.md");
}

#[test]
fn model_error_shows_in_drift_and_torque_error() {
    let store = verified(store_model().expect("store model"));
    let description = verified(
        semdyn::formats::read(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("models/youbot/description.urdf"),
            None,
        )
        .expect("description")
        .chain_to("arm_link_5")
        .expect("the arm without the gripper"),
    );
    let lean = POSES[1];
    let (matched, g_true) =
        hold_with_true_gravity(lean, None, (&store, ModelAngles::Store), 60, None);
    assert_as_committed(&matched, "gravcomp-lean-matched.md");
    // youbot_description's q is the driver's raw angle (docs/youbot.md §"Joint-angle conventions").
    for (name, plant, controller, committed) in [
        (
            "plant 10 % heavier",
            Some(store.with_inertia_scaled(1.1).expect("scaled")),
            (&store, ModelAngles::Store),
            "gravcomp-lean-plant-heavier.md",
        ),
        (
            "youbot_description as the controller",
            None,
            (&description, ModelAngles::Raw),
            "gravcomp-lean-description.md",
        ),
    ] {
        let (r, g) = hold_with_true_gravity(lean, plant, controller, 60, None);
        assert_as_committed(&r, committed);
        let end_torque_error: Vec<f64> = (0..5).map(|j| r.mean_torque[j] - g[j]).collect();
        println!(
            "{name}: {} cycles, fault {:?}; max drift {:?} mrad; mean τ − true g at the end {:?} N·m",
            r.cycles,
            r.fault,
            r.max_drift.map(|d| d * 1e3),
            end_torque_error
        );
        // The defect shows: more drift than with the matched model on some joint, or
        // a torque error beyond the matched run's.
        let worse_drift = (0..5).any(|j| r.max_drift[j] > matched.max_drift[j] + 1e-6);
        let matched_error = (0..5).map(|j| (matched.mean_torque[j] - g_true[j]).abs());
        let worse_torque = end_torque_error
            .iter()
            .zip(matched_error)
            .any(|(e, m)| e.abs() > m + 1e-3);
        assert!(worse_drift || worse_torque, "{name}: {r:?}");
    }
}

#[test]
fn the_matched_model_holds_six_poses_for_a_minute_within_a_milliradian() {
    let model = verified(store_model().expect("store model"));
    for pose in POSES {
        let r = hold(pose, None, &model, 60);
        assert!(r.fault.is_none(), "{pose:?}: {:?}", r.fault);
        assert_eq!(r.cycles, 60_000);
        for (j, d) in r.max_drift.iter().enumerate() {
            assert!(
                *d < 1e-3,
                "{pose:?}: J{} drifted {d} rad\n{}",
                j + 1,
                r.to_markdown("run")
            );
        }
        println!(
            "{pose:?}: max drift {:?} mrad",
            r.max_drift.map(|d| d * 1e3)
        );
    }
}
