//! A gravity-compensation cycle at 1 kHz allocates nothing on the control thread: the
//! controller's `g(q)` (in its workspace), the safety layer's checks and the bus's
//! process-data exchange with the emulated arm. A counting allocator (per thread, so
//! the emulator's and other tests' threads do not count) sees no allocation over a
//! thousand cycles after the first few.

use semdyn::control::gravcomp::GravityCompensation;
use semdyn::control::safety::{SafetyLayer, SafetyLimits, TorqueLimitSet};
use semdyn::sim::ArmConfig;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::verify::{VerifyOptions, verify};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;

#[path = "support/simulated_arm.rs"]
mod simulated_arm;

#[path = "support/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations;

#[test]
fn a_controller_cycle_through_the_safety_layer_and_the_bus_allocates_nothing() {
    let offsets = CandleOffsets::quick_reference();
    let store = semdyn::youbot::reference::store_model().expect("store model");
    let model = verify(store, &VerifyOptions::default().states(20), |_| ()).expect("verified");
    let mut controller = GravityCompensation::new(&model, offsets).expect("controller");
    let config = ArmConfig::new(JointFirmware::V2_00)
        .pose(RawAngles::candle(&offsets))
        .initialized();
    let (arm, _sim) = simulated_arm::bring_up(config, simulated_arm::generous());
    let mut layer =
        SafetyLayer::new(arm, SafetyLimits::youbot(TorqueLimitSet::Existing)).expect("layer");
    let mut state = layer
        .torque_cycle(&semdyn::youbot::JointTorques::zero())
        .expect("first cycle");
    // A few cycles first: anything grown once (a buffer reaching its steady size)
    // is not a per-cycle allocation.
    for _ in 0..10 {
        let torques = controller.torques(&state).expect("g");
        state = layer.torque_cycle(&torques).expect("cycle");
    }
    let mut max_torque = 0.0f64;
    let (allocations, ()) = allocations(|| {
        for _ in 0..1000 {
            let torques = controller.torques(&state).expect("g");
            max_torque = torques
                .as_array()
                .iter()
                .fold(max_torque, |m, t| m.max(t.abs()));
            state = layer.torque_cycle(&torques).expect("cycle");
        }
    });
    assert_eq!(allocations, 0, "allocations in 1000 cycles");
    // The cycles did real work: the candle pose needs a little torque on J2–J4
    // (the store model's CoMs are off the vertical), and nothing tripped.
    assert!(max_torque > 1e-3 && max_torque < 10.0, "{max_torque}");
}

#[test]
fn a_tracking_cycle_allocates_nothing_in_any_scheme() {
    use semdyn::control::tracking::{Desired, Gains, Scheme, Tracker, TrackerConfig};
    use semdyn::control::trajectory::{Sine, Trajectory};
    use semdyn::control::velocity::{Estimator, VelocityEstimator};
    let offsets = CandleOffsets::quick_reference();
    let store = semdyn::youbot::reference::store_model().expect("store model");
    let model = verify(store, &VerifyOptions::default().states(20), |_| ()).expect("verified");
    let candle = *RawAngles::candle(&offsets).as_array();
    let sine = Sine::new(&candle, &[0.0, 0.2, -0.2, 0.3, 0.4], 10.0).expect("sine");
    for scheme in Scheme::ALL {
        let mut tracker =
            Tracker::new(&model, TrackerConfig::new(scheme, Gains::thesis())).expect("tracker");
        let mut estimator =
            VelocityEstimator::new(Estimator::MovingAverage { window: 10 }, 5, 1e-3).expect("ma");
        let mut config = ArmConfig::new(JointFirmware::V2_00)
            .pose(RawAngles::candle(&offsets))
            .initialized();
        // The thesis's J5 gains need the rotors' inertia to be stable.
        config.plant.rotor_inertia = semdyn::sim::plant::rotor_inertia();
        let (arm, _sim) = simulated_arm::bring_up(config, simulated_arm::generous());
        let mut layer =
            SafetyLayer::new(arm, SafetyLimits::youbot(TorqueLimitSet::Existing)).expect("layer");
        let mut state = layer
            .torque_cycle(&semdyn::youbot::JointTorques::zero())
            .expect("first cycle");
        let mut desired = Desired::default();
        let mut qd = [0.0; 5];
        let mut cycle = |k: usize, state: &mut semdyn::bus::ArmState| {
            sine.sample(
                k as f64 * 1e-3,
                &mut desired.q,
                &mut desired.qd,
                &mut desired.qdd,
            );
            let q = state.joints.map(|j| j.position);
            estimator.update(&q, &mut qd);
            let t = tracker.cycle(&desired, &q, &qd).expect("torques");
            let command = semdyn::youbot::JointTorques::try_new(t.total).expect("finite");
            *state = layer.torque_cycle(&command).expect("cycle");
            t.total.iter().fold(0.0f64, |m, x| m.max(x.abs()))
        };
        for k in 0..10 {
            let _ = cycle(k, &mut state);
        }
        let mut largest = 0.0f64;
        let (allocations, ()) = allocations(|| {
            for k in 10..1010 {
                largest = largest.max(cycle(k, &mut state));
            }
        });
        assert_eq!(allocations, 0, "{scheme:?}: allocations in 1000 cycles");
        assert!(largest > 1e-3, "{scheme:?}: the cycles commanded torque");
    }
}
