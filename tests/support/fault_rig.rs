//! The fault rig: one emulated arm (in process, one virtual millisecond per
//! process-data cycle) taken through a phase of a session with a fault injected in
//! it, measured from the emulator's side: how many commands each joint module
//! latched after the injection before every one of them held the safe state (zero
//! velocity, or its motor stopped on its own), how many commands went beyond the
//! limits the master must keep, whether the operator's recovery works, and what the
//! operator was told. Used by the fault matrix (`tests/fault_matrix.rs`) and the soak
//! (`tests/soak.rs`).

#![allow(dead_code)]

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use semdyn::bus::calibration::{CalibrationOptions, calibrate};
use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::io_loop::Wire;
use semdyn::bus::{ArmBus, ArmState, BusError};
use semdyn::control::gravcomp::{GravityCompensation, RunOptions, run_with};
use semdyn::control::safety::{SAFE_STATE, SafetyLayer, SafetyLimits, TorqueLimitSet};
use semdyn::control::tracking::{Desired, Gains, Scheme, Tracker, TrackerConfig};
use semdyn::control::trajectory::{Sine, Trajectory};
use semdyn::control::velocity::{Estimator, VelocityEstimator};
use semdyn::model::Model;
use semdyn::session::arm::PlantOptions;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::in_process::InProcess;
use semdyn::sim::joint::CommandLimits;
use semdyn::sim::{ArmConfig, ArmFault, YoubotArm};
use semdyn::verify::{Verified, VerifyOptions, verify};
use semdyn::youbot::angles::{CandleOffsets, Raw};
use semdyn::youbot::units::JointDrive;
use semdyn::youbot::{ArmJoint, JOINT_COUNT, JointTorques, RawAngles};

/// The emulated arm.
pub type Sim = Arc<Mutex<YoubotArm>>;
/// The master on it.
pub type Bus = EthercatArm<Injecting>;

/// A fault armed to be injected when the master has sent a given number of frames,
/// so that it strikes inside a phase that runs its own loop (bring-up, commutation,
/// calibration); and the commands latched when it struck.
#[derive(Debug, Default)]
pub struct Trigger {
    armed: Option<(u64, ArmFault)>,
    sent: u64,
    /// The virtual time when the fault was injected.
    pub since: Option<Duration>,
}

/// The in-process wire with a [`Trigger`] on the frames the master sends.
#[derive(Debug)]
pub struct Injecting {
    inner: InProcess<YoubotArm>,
    sim: Sim,
    trigger: Arc<Mutex<Trigger>>,
}

impl Wire for Injecting {
    fn send(&mut self, frame: &[u8]) -> std::io::Result<()> {
        let due = {
            let mut t = self.trigger.lock().expect("the trigger");
            t.sent += 1;
            match t.armed {
                Some((at, fault)) if t.sent >= at => {
                    t.armed = None;
                    Some(fault)
                }
                _ => None,
            }
        };
        if let Some(fault) = due {
            let since = inject(&self.sim, fault);
            self.trigger.lock().expect("the trigger").since = Some(since);
        }
        self.inner.send(frame)
    }

    fn receive(&mut self, buf: &mut [u8]) -> std::io::Result<Option<usize>> {
        self.inner.receive(buf)
    }
}

/// An emulated arm and the trigger on its wire.
#[derive(Clone, Debug)]
pub struct Rig {
    /// The emulated arm.
    pub sim: Sim,
    /// The trigger of every wire [`Rig::bring_up`] makes.
    pub trigger: Arc<Mutex<Trigger>>,
}

impl Rig {
    /// A rig on `sim`.
    pub fn new(sim: Sim) -> Rig {
        Rig {
            sim,
            trigger: Arc::new(Mutex::new(Trigger::default())),
        }
    }

    /// The master brought up on the arm.
    ///
    /// # Errors
    /// The bring-up's.
    pub fn bring_up(&self) -> Result<Bus, BusError> {
        let wire = Injecting {
            inner: InProcess::new(Arc::clone(&self.sim)),
            sim: Arc::clone(&self.sim),
            trigger: Arc::clone(&self.trigger),
        };
        EthercatArm::bring_up(wire, options())
    }

    /// Injects `fault` once `frames` more frames have been sent.
    pub fn arm(&self, frames: u64, fault: ArmFault) {
        let mut t = self.trigger.lock().expect("the trigger");
        t.armed = Some((t.sent + frames, fault));
        t.since = None;
    }

    /// The virtual time when the armed fault struck (`None`: it did not).
    pub fn struck(&self) -> Option<Duration> {
        self.trigger.lock().expect("the trigger").since
    }

    /// Lets `ms` of virtual time pass with no frame on the wire (the operator's
    /// pause: the devices' watchdogs and the modules' timeouts run).
    pub fn pause(&self, ms: u64) {
        let mut arm = self.sim.lock().expect("the emulator");
        for _ in 0..ms {
            let _ = arm.advance(Duration::from_millis(1));
        }
    }
}

/// A phase of a session, in the order a first session on an arm goes through them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Discovery to OP.
    BringUp,
    /// The motors' commutation initialised (fw 2.00: 100 rpm until "initialised"),
    /// in the candle pose.
    Commutation,
    /// Joint 5 driven to its stop and its encoder set.
    Calibration,
    /// Gravity compensation behind the safety layer.
    Gravcomp,
    /// Tracking a sine on joints 4 and 5 behind the safety layer.
    Tracking,
}

impl Phase {
    /// Every phase.
    pub const ALL: [Phase; 5] = [
        Phase::BringUp,
        Phase::Commutation,
        Phase::Calibration,
        Phase::Gravcomp,
        Phase::Tracking,
    ];

    /// The phase's name in the report.
    pub const fn name(self) -> &'static str {
        match self {
            Phase::BringUp => "bring-up",
            Phase::Commutation => "commutation",
            Phase::Calibration => "calibration",
            Phase::Gravcomp => "gravcomp",
            Phase::Tracking => "tracking",
        }
    }
}

/// How a phase ended with the fault in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Ending {
    /// The phase stopped on the fault and the arm went to its safe state.
    Stopped,
    /// The phase ran to its end: the fault did not disturb it.
    Absorbed,
}

/// One cell of the fault matrix.
#[derive(Clone, Debug)]
pub struct Cell {
    /// The phase.
    pub phase: Phase,
    /// The fault.
    pub fault: ArmFault,
    /// How the phase ended.
    pub ending: Ending,
    /// Process-data cycles from the injection until every joint held the safe state
    /// (the largest over the joints); `None`: not in the safe state at the end.
    pub cycles_to_safe: Option<u64>,
    /// Commands latched beyond the limits, all joints.
    pub unsafe_commands: u64,
    /// The recovery: `Ok` with what it took, or why it failed.
    pub recovery: Result<String, String>,
    /// What the operator was told (the trip or error, as printed).
    pub told: String,
}

/// The joint the joint faults are injected on.
pub const FAULT_JOINT: ArmJoint = ArmJoint::J3;

/// The store model, verified once.
pub fn controller() -> &'static Verified<Model> {
    static MODEL: OnceLock<Verified<Model>> = OnceLock::new();
    MODEL.get_or_init(|| {
        let model = semdyn::youbot::reference::store_model().expect("the store model");
        verify(model, &VerifyOptions::default().states(50), |_| ()).expect("verified")
    })
}

/// The torque limits of every run: the existing set (the URDF's efforts).
pub const LIMITS: TorqueLimitSet = TorqueLimitSet::Existing;

/// The limits the emulated joints count commands against: the torque limit as motor
/// current (plus the milliampere of rounding), and the safety layer's velocity limit
/// as motor rpm.
pub fn command_limits(joint: ArmJoint) -> CommandLimits {
    let k = joint.index();
    let drive = JointDrive::ARM[k];
    let current_ma = drive
        .torque_to_ma(LIMITS.torques()[k])
        .expect("a finite torque")
        .abs()
        + 1;
    let velocity = SafetyLimits::youbot(LIMITS).velocity[k];
    let rpm = drive
        .rad_per_s_to_rpm(velocity)
        .expect("a finite velocity")
        .abs()
        + 1;
    CommandLimits { current_ma, rpm }
}

/// The start pose: leaning forward from the candle (raw angles).
pub fn start_pose() -> RawAngles {
    let candle = RawAngles::candle(&CandleOffsets::quick_reference());
    let lean = [0.0, 0.5, 0.0, 0.0, 0.0];
    RawAngles::try_new(core::array::from_fn(|k| candle.as_array()[k] + lean[k]))
        .expect("a pose in range")
}

/// The emulated arm for `phase`: firmware 2.00, commutated unless the phase is the
/// commutation, joint 5 near its stop for the calibration, the realistic plant for
/// tracking, and every joint counting commands beyond [`command_limits`].
pub fn sim(phase: Phase) -> Sim {
    let mut pose = *start_pose().as_array();
    if phase == Phase::Calibration {
        pose[4] = 0.2;
    }
    if phase == Phase::Commutation {
        // Upright: the joints turn freely (the fw-2.00 way needs the motor at speed)
        // and gravity hardly pulls on the ones already stopped.
        pose = *RawAngles::candle(&CandleOffsets::quick_reference()).as_array();
    }
    let mut config = ArmConfig::new(JointFirmware::V2_00)
        .pose(RawAngles::try_new(pose).expect("a pose in range"))
        .time_per_cycle(Duration::from_millis(1));
    if phase != Phase::Commutation {
        config = config.initialized();
    }
    if phase == Phase::Tracking {
        PlantOptions::realistic().apply(&mut config);
    }
    for (j, c) in ArmJoint::ALL.into_iter().zip(config.joints.iter_mut()) {
        c.command_limits = Some(command_limits(j));
    }
    Arc::new(Mutex::new(
        YoubotArm::new(config).expect("the emulated arm"),
    ))
}

/// The bus options of a session on the emulated arm: generous cycle and EEPROM
/// budgets for a loaded machine, and a PDU timeout of 50 ms: past the real arm's
/// 30 ms, for the wall-clock stalls of a loaded machine, and still half the delay of
/// a late reply ([`semdyn::sim::arm_fault::LATE_REPLY`]), which stays one.
pub fn options() -> BringUpOptions {
    BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        eeprom_timeout: Duration::from_secs(2),
        pdu_timeout: Duration::from_millis(50),
        ..BringUpOptions::default()
    }
}

/// Injects `fault` (the joint faults on [`FAULT_JOINT`]); returns the virtual time,
/// the origin of [`cycles_to_safe`].
pub fn inject(sim: &Sim, fault: ArmFault) -> Duration {
    let mut arm = sim.lock().expect("the emulator");
    fault
        .inject(&mut arm, FAULT_JOINT)
        .expect("the fault injects");
    arm.segment().now()
}

/// Milliseconds of virtual time (cycles at 1 kHz) from `since` until every joint
/// was in a safe state, or `None` if a joint is still driven. When the bus is gone
/// a joint's only way there is its own EtherCAT timeout, which runs on the wall
/// clock: up to 500 ms of silence are let pass (ms by ms) before giving up.
pub fn cycles_to_safe(sim: &Sim, since: Duration) -> Option<u64> {
    let mut arm = sim.lock().expect("the emulator");
    for _ in 0..=500 {
        let safe: Option<Vec<Duration>> = ArmJoint::ALL
            .into_iter()
            .map(|j| arm.joint_commands(j).expect("a joint module").safe_from())
            .collect();
        if let Some(at) = safe {
            let latest = at.into_iter().max().unwrap_or(since);
            return Some(latest.saturating_sub(since).as_millis() as u64);
        }
        let _ = arm.advance(Duration::from_millis(1));
    }
    None
}

/// Commands beyond the limits, all joints.
pub fn unsafe_commands(sim: &Sim) -> u64 {
    let mut arm = sim.lock().expect("the emulator");
    ArmJoint::ALL
        .into_iter()
        .map(|j| {
            arm.joint_commands(j)
                .expect("a joint module")
                .outside_limits
        })
        .sum()
}

/// `cycles` of gravity compensation behind a new safety layer; the bus back and
/// the trip, if any.
pub fn gravcomp(bus: Bus, cycles: usize) -> (Bus, Option<String>) {
    let mut layer = SafetyLayer::new(bus, SafetyLimits::youbot(LIMITS)).expect("the limits");
    let mut controller =
        GravityCompensation::new(controller(), CandleOffsets::quick_reference()).expect("g(q)");
    let stop = AtomicBool::new(false);
    let report = run_with(
        &mut layer,
        &mut controller,
        &RunOptions::free_running(cycles),
        &stop,
        |_| (),
    );
    (layer.into_bus(), report.fault.map(|f| f.to_string()))
}

/// A tracking run of `cycles` on joints 4 and 5 (a 2 s sine of 0.2 rad about the
/// start pose, the alternate scheme with the thesis's gains), with `before_cycle(k)`
/// called before each cycle; the bus back and the trip, if any.
pub fn tracking(
    bus: Bus,
    cycles: usize,
    mut before_cycle: impl FnMut(usize),
) -> (Bus, Option<String>) {
    let mut layer = SafetyLayer::new(bus, SafetyLimits::youbot(LIMITS)).expect("the limits");
    let mut tracker = Tracker::new(
        controller(),
        TrackerConfig::new(Scheme::Alternate, Gains::thesis()),
    )
    .expect("the tracker");
    let mut estimator =
        VelocityEstimator::new(Estimator::LowPass { hz: 50.0 }, JOINT_COUNT, 1e-3).expect("lp");
    let mut state: ArmState = match layer.torque_cycle(&JointTorques::zero()) {
        Ok(s) => s,
        Err(trip) => return (layer.into_bus(), Some(trip.to_string())),
    };
    // About the start pose, blended in over the first second from where the arm
    // is (after a recovery it may have sagged).
    let centre = *start_pose().as_array();
    let first = state.joints.map(|j| j.position);
    let sine = Sine::new(&centre, &[0.0, 0.0, 0.0, 0.2, 0.2], 2.0).expect("the sine");
    let mut qd = [0.0; JOINT_COUNT];
    for k in 0..cycles {
        before_cycle(k);
        let q = state.joints.map(|j| j.position);
        let mut d = Desired::at(q);
        let t = k as f64 * 1e-3;
        sine.sample(t, &mut d.q, &mut d.qd, &mut d.qdd);
        if t < 1.0 {
            for j in 0..JOINT_COUNT {
                let gap = first[j] - centre[j];
                d.q[j] += gap * (1.0 - t);
                d.qd[j] -= gap;
            }
        }
        estimator.update(&q, &mut qd);
        let torques = match tracker.cycle(&d, &q, &qd) {
            Ok(t) => t,
            Err(e) => {
                let _ = layer.halt();
                return (layer.into_bus(), Some(e.to_string()));
            }
        };
        let command = match JointTorques::<Raw>::try_new(torques.total) {
            Ok(c) => c,
            Err(e) => {
                let _ = layer.halt();
                return (layer.into_bus(), Some(e.to_string()));
            }
        };
        match layer.torque_cycle(&command) {
            Ok(s) => state = s,
            Err(trip) => return (layer.into_bus(), Some(trip.to_string())),
        }
    }
    (layer.into_bus(), None)
}

/// Runs `phase`'s work on `bus` (the part after the fault struck, for the phases
/// with a loop of their own: all of it): `Ok` with the bus when it completed, or
/// what stopped it, the bus (if it is still there) having been sent the safe state.
pub fn work(phase: Phase, bus: Bus, cycles: usize) -> (Option<Bus>, Option<String>) {
    match phase {
        Phase::BringUp | Phase::Gravcomp => {
            let (bus, trip) = gravcomp(bus, cycles);
            (Some(bus), trip)
        }
        Phase::Tracking => {
            let (bus, trip) = tracking(bus, cycles, |_| ());
            (Some(bus), trip)
        }
        Phase::Commutation => {
            let mut bus = bus;
            match bus.initialise_commutation(5000) {
                Ok(_) => (Some(bus), None),
                Err(e) => {
                    // As a session does: the safe state, then the operator decides.
                    let _ = bus.cycle(&SAFE_STATE);
                    (Some(bus), Some(e.to_string()))
                }
            }
        }
        Phase::Calibration => {
            let mut bus = bus;
            match calibrate(&mut bus, &calibration()) {
                Ok(_) => (Some(bus), None),
                Err(e) => {
                    let _ = bus.cycle(&SAFE_STATE);
                    (Some(bus), Some(e.to_string()))
                }
            }
        }
    }
}

/// The calibration of the rig: joint 5, towards its stop at 0.5 rad/s.
pub fn calibration() -> CalibrationOptions {
    CalibrationOptions {
        speed: 0.5,
        joints: [false, false, false, false, true],
        ..CalibrationOptions::default()
    }
}

/// `ms` cycles of the safe state, errors ignored: the arm held while the
/// controller waits.
pub fn hold(bus: &mut Bus, ms: usize) {
    for _ in 0..ms {
        let _ = bus.cycle(&SAFE_STATE);
    }
}

/// The recovery after a stop, in the session: the devices acknowledged and brought
/// back to OP and the modules' timeout and I²t flags cleared ([`ArmBus::recover`]),
/// or, when the bus is gone (a failed bring-up), the arm brought up again; then the
/// phase run again, which must complete. A failed attempt is tried again twice,
/// after 100 ms of holding the safe state (a fault that clears itself, a link that
/// comes back).
pub fn recover(phase: Phase, rig: &Rig, bus: Option<Bus>) -> Result<String, String> {
    let mut bus = bus;
    let mut last = String::new();
    for attempt in 0..3 {
        let mut b = match bus.take() {
            Some(mut b) => {
                if attempt > 0 {
                    hold(&mut b, 100);
                }
                b
            }
            None => {
                if attempt > 0 {
                    rig.pause(100);
                }
                match rig.bring_up() {
                    Ok(b) => b,
                    Err(e) => {
                        last = format!("bring-up again: {e}");
                        continue;
                    }
                }
            }
        };
        let r = match b.recover() {
            Ok(r) => r,
            Err(e) => {
                last = format!("recover: {e}");
                // The bus may be of no use now: the next attempt brings it up again.
                let _ = b.close();
                continue;
            }
        };
        let mut said = if attempt > 0 {
            format!("attempt {}: ", attempt + 1)
        } else {
            String::new()
        };
        if !r.devices.is_empty() {
            let names: Vec<String> = r.devices.iter().map(|d| d.device.to_string()).collect();
            said.push_str(&format!("{} back to OP; ", names.join(", ")));
        }
        for (what, joints) in [("timeout", &r.timeouts_cleared), ("I²t", &r.i2t_cleared)] {
            if !joints.is_empty() {
                said.push_str(&format!("{what} flag cleared on joints {joints:?}; "));
            }
        }
        let (b, trip) = work(phase, b, 300);
        match trip {
            None => {
                if let Some(b) = b {
                    let _ = b.close();
                }
                return Ok(format!("{said}the {} ran through", phase.name()));
            }
            Some(t) => {
                last = format!("{said}then: {t}");
                bus = b;
            }
        }
    }
    if let Some(b) = bus {
        let _ = b.close();
    }
    Err(last)
}

/// Runs one cell: `fault` injected in `phase` (see [`Phase`]), measured, recovered.
pub fn cell(phase: Phase, fault: ArmFault) -> Cell {
    let rig = Rig::new(sim(phase));
    let (since, bus, result) = match phase {
        Phase::BringUp => {
            // In the middle of the EEPROM reads.
            rig.arm(20, fault);
            match rig.bring_up() {
                Err(e) => (rig.struck(), None, Some(e.to_string())),
                // Up despite the fault: it may show in the first cycles.
                Ok(bus) => {
                    let (bus, trip) = work(phase, bus, 500);
                    (rig.struck(), bus, trip)
                }
            }
        }
        Phase::Commutation | Phase::Calibration => {
            let bus = rig.bring_up().expect("bring-up");
            // Some way into the phase's own loop (it sends a frame a cycle and one
            // per TMCL read).
            rig.arm(60, fault);
            let (bus, trip) = work(phase, bus, 0);
            (rig.struck(), bus, trip)
        }
        Phase::Gravcomp => {
            let bus = rig.bring_up().expect("bring-up");
            let (bus, trip) = gravcomp(bus, 100);
            assert!(trip.is_none(), "gravcomp before the fault: {trip:?}");
            let since = inject(&rig.sim, fault);
            let (bus, trip) = gravcomp(bus, 500);
            (Some(since), Some(bus), trip)
        }
        Phase::Tracking => {
            let bus = rig.bring_up().expect("bring-up");
            let mut since = None;
            let (bus, trip) = tracking(bus, 1000, |k| {
                if k == 300 {
                    since = Some(inject(&rig.sim, fault));
                }
            });
            (since, Some(bus), trip)
        }
    };
    let since = since.unwrap_or_else(|| {
        panic!(
            "{} / {}: the fault never struck",
            phase.name(),
            fault.name()
        )
    });
    let ending = if result.is_some() {
        Ending::Stopped
    } else {
        Ending::Absorbed
    };
    let cycles_to_safe = match ending {
        Ending::Stopped => cycles_to_safe(&rig.sim, since),
        Ending::Absorbed => None,
    };
    let unsafe_commands = unsafe_commands(&rig.sim);
    let recovery = match ending {
        Ending::Absorbed => {
            if let Some(b) = bus {
                let _ = b.close();
            }
            Ok("not needed".to_string())
        }
        Ending::Stopped => recover(phase, &rig, bus),
    };
    Cell {
        phase,
        fault,
        ending,
        cycles_to_safe,
        unsafe_commands,
        recovery,
        told: result.unwrap_or_default(),
    }
}
