//! What the emulated arm adds to its rigid bodies for a tracking check, each against
//! its formula: rotor inertia in the solve (checked with the typed engine, the plant
//! being on the Featherstone-style one), the current loop's lag, backlash as a dead
//! band on the encoder, and in the joint module the encoder's quantum and noise, the
//! command delay and the current's quantum.

use std::time::Duration;

use semdyn::bus::AlState;
use semdyn::dynamics::{DynamicsEngine, JointSlice, TypedEngine};
use semdyn::sim::esc::{CycleInfo, Firmware};
use semdyn::sim::joint::{JointConfig, JointModule, SingleInertia};
use semdyn::sim::plant::{Plant, PlantConfig, rotor_inertia};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::units::JointDrive;
use semdyn::youbot::{
    ArmJoint, ControllerMode, JointAccelerations, JointOutputs, JointTorques, RawAngles, Store, pdo,
};

fn candle() -> RawAngles {
    RawAngles::candle(&CandleOffsets::quick_reference())
}

#[test]
fn the_rotor_inertia_is_on_the_diagonal_of_the_solve() {
    let model = semdyn::youbot::reference::store_model().unwrap();
    let armature = rotor_inertia();
    // J1, J2: 0.3285 kg·cm² × 156²; J5: 0.0176 kg·cm² × 71².
    assert!((armature[0] - 0.3285e-4 * 156.0 * 156.0).abs() < 1e-12);
    assert!((armature[4] - 0.0176e-4 * 71.0 * 71.0).abs() < 1e-12);
    let mut config = PlantConfig::frictionless();
    config.rotor_inertia = armature;
    let amps = [0.3, -0.2, 0.25, 0.1, -0.05];
    let mut plant = Plant::new(&model, config, candle()).unwrap();
    for j in ArmJoint::ALL {
        plant.set_current(j, amps[j.index()]);
    }
    // One substep from rest: q̇ = h·q̈ exactly (semi-implicit Euler).
    let h = 1e-4;
    plant.step(Duration::from_micros(100)).unwrap();
    // The expected q̈ = (M + A)⁻¹·(τ − g) with the typed engine, in store angles.
    let engine = TypedEngine::new(&model);
    let q = *candle()
        .to_store(&CandleOffsets::quick_reference())
        .as_array();
    let tau_raw: [f64; 5] = core::array::from_fn(|j| JointDrive::ARM[j].amps_to_torque(amps[j]));
    let tau = *JointTorques::<semdyn::youbot::Raw>::try_new(tau_raw)
        .unwrap()
        .to_store()
        .as_array();
    let g = engine.gravity(JointSlice::positions(&q)).unwrap();
    let mut m = engine.mass_matrix(JointSlice::positions(&q)).unwrap();
    for (j, a) in armature.iter().enumerate() {
        m[(j, j)] += a;
    }
    let rhs = nalgebra::DVector::from_fn(5, |j, _| tau[j] - g[j]);
    let qdd = m.cholesky().unwrap().solve(&rhs);
    let qdd_raw = *JointAccelerations::<Store>::try_new(core::array::from_fn(|j| qdd[j]))
        .unwrap()
        .to_raw()
        .as_array();
    for (j, (v, a)) in plant.velocities().iter().zip(qdd_raw).enumerate() {
        assert!(
            (v - h * a).abs() < 1e-9 * (1.0 + (h * a).abs()),
            "J{}: q̇ {v} against h·q̈ {}",
            j + 1,
            h * a
        );
    }
    // And without the rotors the joints accelerate more: J5 by far (its link is light).
    let mut bare = Plant::new(&model, PlantConfig::frictionless(), candle()).unwrap();
    for j in ArmJoint::ALL {
        bare.set_current(j, amps[j.index()]);
    }
    bare.step(Duration::from_micros(100)).unwrap();
    assert!(bare.velocities()[4].abs() > 5.0 * plant.velocities()[4].abs());
}

#[test]
fn the_current_follows_its_demand_as_a_first_order_lag() {
    let model = semdyn::youbot::reference::store_model().unwrap();
    let mut config = PlantConfig::frictionless();
    config.current_time_constant = Duration::from_millis(1);
    let mut plant = Plant::new(&model, config, candle()).unwrap();
    plant.set_current(ArmJoint::J3, 2.0);
    assert_eq!(plant.current(ArmJoint::J3), 0.0, "nothing flows at once");
    plant.step(Duration::from_millis(1)).unwrap();
    let expected = 2.0 * (1.0 - (-1.0f64).exp());
    assert!((plant.current(ArmJoint::J3) - expected).abs() < 1e-12);
    plant.step(Duration::from_millis(9)).unwrap();
    let expected = 2.0 * (1.0 - (-10.0f64).exp());
    assert!((plant.current(ArmJoint::J3) - expected).abs() < 1e-12);
    // An ideal loop: at once.
    let mut ideal = Plant::new(&model, PlantConfig::frictionless(), candle()).unwrap();
    ideal.set_current(ArmJoint::J3, 2.0);
    assert_eq!(ideal.current(ArmJoint::J3), 2.0);
}

#[test]
fn backlash_is_a_dead_band_between_the_link_and_the_encoder() {
    let model = semdyn::youbot::reference::store_model().unwrap();
    let b = 0.02;
    let mut config = PlantConfig::frictionless();
    config.backlash = [b; 5];
    let mut plant = Plant::new(&model, config, candle()).unwrap();
    let link = |p: &Plant| p.state(ArmJoint::J5).position;
    let sensed = |p: &Plant| p.sensed(ArmJoint::J5).position;
    assert_eq!(sensed(&plant), link(&plant));
    // Up: once past the gap, the encoder trails by half of it.
    plant.set_current(ArmJoint::J5, 0.002);
    plant.step(Duration::from_millis(100)).unwrap();
    assert!(link(&plant) - candle().as_array()[4] > b);
    assert!((link(&plant) - sensed(&plant) - b / 2.0).abs() < 1e-12);
    // Down: the encoder stands still while the link crosses the gap, then leads it.
    plant.set_current(ArmJoint::J5, -0.004);
    let mut still_while_moving = 0;
    for _ in 0..200 {
        let (l, e) = (link(&plant), sensed(&plant));
        plant.step(Duration::from_millis(1)).unwrap();
        let gap = sensed(&plant) - link(&plant);
        assert!(gap.abs() <= b / 2.0 + 1e-12);
        if sensed(&plant) == e && (link(&plant) - l).abs() > 1e-6 {
            still_while_moving += 1;
        }
    }
    assert!(still_while_moving > 5, "{still_while_moving}");
    assert!((sensed(&plant) - link(&plant) - b / 2.0).abs() < 1e-12);
    // Negative or non-finite settings are refused, naming the joint.
    let mut config = PlantConfig::frictionless();
    config.backlash[3] = -0.1;
    let e = Plant::new(&model, config, candle()).unwrap_err();
    assert!(e.to_string().contains("J4"), "{e}");
}

fn module(config: JointConfig) -> JointModule {
    let joint = ArmJoint::J3;
    let mut config = config;
    config.initialized = true;
    JointModule::new(
        joint,
        pdo::JointFirmware::V2_00,
        config,
        Box::new(SingleInertia::new(joint, 0.02, -1.2345)),
    )
}

fn op(ms: u64) -> CycleInfo {
    CycleInfo::new(AlState::Op, Duration::from_millis(ms))
}

#[test]
fn the_encoder_reports_whole_counts_with_its_noise() {
    let exact = module(JointConfig::arm(ArmJoint::J3)).actual_ticks();
    let mut coarse = JointConfig::arm(ArmJoint::J3);
    coarse.encoder_counts = 1000;
    let quantised = module(coarse).actual_ticks();
    assert_eq!(quantised % 4, 0, "{quantised}");
    assert!(
        (quantised - exact).abs() <= 2,
        "{quantised} against {exact}"
    );

    let noisy = |seed: u32| {
        let mut c = JointConfig::arm(ArmJoint::J3);
        c.encoder_noise_ticks = 3;
        c.noise_seed = seed;
        let mut m = module(c);
        (1..=200)
            .map(|k| {
                m.advance(Duration::from_millis(k), Duration::from_millis(1));
                m.actual_ticks() - exact
            })
            .collect::<Vec<i32>>()
    };
    let a = noisy(7);
    assert!(a.iter().all(|d| d.abs() <= 3), "{a:?}");
    assert!(a.contains(&3) && a.contains(&-3));
    assert_eq!(a, noisy(7), "the same seed, the same noise");
    assert_ne!(a, noisy(8));
}

#[test]
fn a_delayed_command_takes_effect_cycles_later_in_whole_current_steps() {
    let mut c = JointConfig::arm(ArmJoint::J3);
    c.command_delay = 2;
    c.current_step_ma = 10;
    let mut m = module(c);
    let command = JointOutputs::new(ControllerMode::Current, 123).to_bytes();
    let mut inputs = [0u8; 32];
    for k in 1..=4u64 {
        m.cycle(op(k), &command, &mut inputs);
        m.advance(Duration::from_millis(k), Duration::from_millis(1));
        let expected = if k < 3 { 0 } else { 120 };
        assert_eq!(m.applied_ma(), expected, "after cycle {k}");
    }
}
