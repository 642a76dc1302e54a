//! Gravity compensation over the in-process emulated arm (ethercrab, the joint
//! firmware models, the plant), behind the safety layer: 60 s of virtual time in the
//! candle pose and five other poses, the controller's model equal to the plant's.
//! The drift stays below 1 mrad on every joint.

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::in_process::InProcess;
use semdyn::control::gravcomp::{GravityCompensation, RunOptions, RunReport, run};
use semdyn::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use semdyn::model::Model;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::{ArmConfig, YoubotArm};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::reference::store_model;

/// Raw poses: the candle and five others, as offsets from it \[rad\].
const POSES: [[f64; 5]; 6] = [
    [0.0; 5],
    [0.0, 0.5, 0.0, 0.0, 0.0],
    [0.0, -0.5, 0.5, 0.0, 0.0],
    [0.5, 0.3, -0.6, 0.4, 0.0],
    [0.0, 0.6, -1.0, 0.8, 0.5],
    [-0.8, -0.4, 0.3, -0.5, -0.5],
];

fn hold(pose: [f64; 5], plant: Option<Model>, controller: &Model, seconds: usize) -> RunReport {
    let offsets = CandleOffsets::quick_reference();
    let candle = RawAngles::candle(&offsets);
    let q = core::array::from_fn(|k| candle.as_array()[k] + pose[k]);
    let mut config = ArmConfig::new(JointFirmware::V200)
        .pose(RawAngles::try_new(q).expect("pose"))
        .initialized()
        .time_per_cycle(Duration::from_millis(1));
    config.model = plant;
    let sim = Arc::new(Mutex::new(YoubotArm::new(config).expect("the arm")));
    let options = BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        pdu_timeout: Duration::from_secs(2),
        eeprom_timeout: Duration::from_secs(2),
        ..BringUpOptions::default()
    };
    let arm = EthercatArm::bring_up(InProcess::new(sim), options).expect("bring-up");
    let mut layer =
        SafetyLayer::new(arm, SafetyLimits::youbot(TorqueLimitSet::Existing)).expect("layer");
    let gc = GravityCompensation::new(controller, offsets).expect("controller");
    run(
        &mut layer,
        &gc,
        &RunOptions::free_running(seconds * 1000),
        &AtomicBool::new(false),
    )
}

#[test]
fn the_matched_model_holds_six_poses_for_a_minute_within_a_milliradian() {
    let model = store_model().expect("store model");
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
