//! The arm a session runs on: the emulated arm in this process (with what its
//! emulation adds to the rigid bodies, [`PlantOptions`]) or EtherCAT on an interface;
//! bringing either up to OP; what a session says while it does ([`Event`]) and why it
//! cannot start ([`SessionError`]).

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::bus::BusError;
use crate::bus::ethercat::{BringUpOptions, EthercatArm};
use crate::control::GainsError;
use crate::control::LimitsError;
use crate::control::tracking::TrackingError;
use crate::control::trajectory::TrajectoryError;
use crate::model::{Model, ModelError};
use crate::sim::esc::sii::youbot::JointFirmware;
use crate::sim::in_process::InProcess;
use crate::sim::plant::rotor_inertia;
use crate::sim::{ArmConfig, ArmFault, SimError, YoubotArm};
use crate::youbot::gravity::GravityError;
use crate::youbot::{ArmJoint, JOINT_COUNT, RawAngles};

/// Which arm.
#[derive(Debug)]
pub enum Arm {
    /// The emulated arm in this process: each cycle advances its virtual time by
    /// 1 ms, so the run goes as fast as the machine.
    Emulated(EmulatedArm),
    /// EtherCAT on a network interface (the real arm, or `semdyn emulate` on a veth
    /// end), at 1 kHz of the wall clock, after the commutation is initialised.
    Ethercat {
        /// The interface.
        iface: String,
        /// The SII identity every device must have
        /// ([`BringUpOptions::identity`]); `None`: names only.
        identity: Option<crate::bus::ArmIdentity>,
    },
}

/// The emulated arm of a run.
#[derive(Debug)]
pub struct EmulatedArm {
    /// The joints' firmware.
    pub firmware: JointFirmware,
    /// The start pose.
    pub pose: RawAngles,
    /// The arm's "true" model (`None`: the store model), to simulate model error.
    pub plant: Option<Box<Model>>,
    /// Every link of the plant this many times as dense (mass, first moment and
    /// inertia); 1 leaves it as it is.
    pub plant_scale: f64,
    /// A fault to inject during the run.
    pub injection: Option<Injection>,
    /// What the emulation adds to the rigid bodies: sensors, actuators, the bus.
    pub realism: PlantOptions,
}

impl EmulatedArm {
    /// The store-model arm with firmware 2.00 at `pose`, without a fault.
    pub fn at(pose: RawAngles) -> EmulatedArm {
        EmulatedArm {
            firmware: JointFirmware::V2_00,
            pose,
            plant: None,
            plant_scale: 1.0,
            injection: None,
            realism: PlantOptions::ideal(),
        }
    }
}

/// A fault injected into the emulated arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Injection {
    /// What.
    pub fault: ArmFault,
    /// On which joint (for the joint faults).
    pub joint: ArmJoint,
    /// Before which cycle (0-based; cycle `k` starts at `k` ms).
    pub before_cycle: usize,
}

/// Why an injection did not happen.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum InjectionFailed {
    /// The emulator refused it.
    #[error(transparent)]
    Emulator(#[from] SimError),
    /// A thread panicked while holding the emulated arm.
    #[error("the emulated arm's lock is poisoned")]
    Poisoned,
}

/// What the run says while it runs.
#[derive(Debug)]
#[non_exhaustive]
pub enum Event {
    /// The arm is in OP.
    InOp {
        /// How long the bring-up took.
        after: Duration,
    },
    /// The commutation of the real arm's motors is being initialised.
    Commutating,
}

/// Why a run could not start.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SessionError {
    /// The controller refuses the model.
    #[error("the controller: {0}")]
    Controller(#[from] GravityError),
    /// The tracking controller refuses the model or the gains.
    #[error("the tracking controller: {0}")]
    Tracking(#[from] TrackingError),
    /// The velocity estimator refuses its settings.
    #[error("the velocity estimator: {0}")]
    Estimator(#[from] GainsError),
    /// The trajectory cannot be made.
    #[error("the trajectory: {0}")]
    Trajectory(#[from] TrajectoryError),
    /// The safety limits are inconsistent.
    #[error("the safety limits: {0}")]
    Limits(#[from] LimitsError),
    /// The emulated arm's plant model cannot be made.
    #[error("the emulated arm's plant: {0}")]
    Plant(#[from] ModelError),
    /// The store model (the default plant) cannot be read.
    #[error("the store model: {0}")]
    StoreModel(#[from] crate::formats::FormatError),
    /// The emulated arm cannot be built.
    #[error("the emulated arm: {0}")]
    Emulator(#[from] SimError),
    /// A raw socket cannot be opened on the interface.
    #[error(
        "interface {iface}: {source} (an AF_PACKET socket needs CAP_NET_RAW: root, setcap, or unshare -Urn)"
    )]
    Socket {
        /// The interface.
        iface: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The raw EtherCAT wire is Linux only.
    #[error("EtherCAT on an interface needs Linux (AF_PACKET)")]
    NoRawSocket,
    /// The arm does not come up, or its commutation fails.
    #[error("{stage}: {source}")]
    Bus {
        /// Which step ("bring-up", "commutation").
        stage: &'static str,
        /// Why.
        #[source]
        source: BusError,
    },
}

/// What the emulated arm adds to its rigid bodies, each a cause of tracking error the
/// seed thesis names (its §4.1): the encoder, the current loop, rotor inertia the
/// controller's model does not have, friction, backlash and the bus's delay. Each
/// value's source or assumption is where the emulator uses it
/// ([`sim::plant`](crate::sim::plant), [`sim::joint`](crate::sim::joint)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantOptions {
    /// The data-sheet rotor inertias ([`rotor_inertia`]) times this (0: none).
    pub rotor_inertia: f64,
    /// The plant's friction (breakaway, Coulomb, viscous) times this.
    pub friction: f64,
    /// The current loop's time constant (0: ideal).
    pub current_time_constant: Duration,
    /// Backlash on every joint \[rad\].
    pub backlash: f64,
    /// The encoder's counts per motor revolution the position is quantised to.
    pub encoder_counts: u32,
    /// The encoder reading's noise \[ticks, ±\].
    pub encoder_noise_ticks: i32,
    /// The current reading's noise \[mA, ±\].
    pub current_noise_ma: i32,
    /// The current's quantum \[mA\].
    pub current_step_ma: i32,
    /// Process-data cycles of delay beyond the exchange's own.
    pub extra_latency: usize,
    /// The noise generators' seed.
    pub seed: u32,
}

impl PlantOptions {
    /// The emulated arm as gravity compensation has it: ideal current loop, no rotor
    /// inertia, no backlash, the 4000-count encoder without noise, 3 mA of current
    /// reading noise, friction as published.
    #[must_use]
    pub fn ideal() -> PlantOptions {
        PlantOptions {
            rotor_inertia: 0.0,
            friction: 1.0,
            current_time_constant: Duration::ZERO,
            backlash: 0.0,
            encoder_counts: crate::youbot::units::TICKS_PER_REVOLUTION,
            encoder_noise_ticks: 0,
            current_noise_ma: crate::sim::joint::CURRENT_NOISE_MA,
            current_step_ma: 1,
            extra_latency: 0,
            seed: 0,
        }
    }

    /// The arm a tracking check should face (the `track` defaults): the data sheet's
    /// rotor inertia, a current loop of 0.5 ms (assumption: the module's 100 µs
    /// current-loop period, docs/youbot.md §"EtherCAT devices and timing", closing in
    /// a few periods), encoder noise of ±2 ticks (assumption: the count's last bits
    /// flicker), whole mA, the published friction, no backlash, no extra delay.
    #[must_use]
    pub fn realistic() -> PlantOptions {
        PlantOptions {
            rotor_inertia: 1.0,
            current_time_constant: Duration::from_micros(500),
            encoder_noise_ticks: 2,
            ..PlantOptions::ideal()
        }
    }

    /// `config` with these options applied (its plant and its five joint modules).
    pub fn apply(&self, config: &mut ArmConfig) {
        let rotor = rotor_inertia();
        let p = &mut config.plant;
        p.rotor_inertia = rotor.map(|r| r * self.rotor_inertia);
        p.current_time_constant = self.current_time_constant;
        p.backlash = [self.backlash; JOINT_COUNT];
        for f in &mut p.friction {
            f.static_torque *= self.friction;
            f.coulomb *= self.friction;
            f.viscous *= self.friction;
        }
        for j in &mut config.joints {
            j.encoder_counts = self.encoder_counts;
            j.encoder_noise_ticks = self.encoder_noise_ticks;
            j.current_noise_ma = self.current_noise_ma;
            j.current_step_ma = self.current_step_ma;
            j.command_delay = self.extra_latency;
            j.noise_seed = self.seed;
        }
    }
}

/// The emulated arm of `e` in OP on the in-process wire, and the emulator itself (to
/// inject faults into, to read its plant).
pub(crate) fn bring_up_emulated(
    e: &EmulatedArm,
    events: &mut impl FnMut(Event),
) -> Result<(EthercatArm<InProcess<YoubotArm>>, Arc<Mutex<YoubotArm>>), SessionError> {
    let mut config = ArmConfig::new(e.firmware)
        .pose(e.pose)
        .initialized()
        .time_per_cycle(Duration::from_millis(1));
    e.realism.apply(&mut config);
    config.model = e.plant.as_deref().cloned();
    if e.plant_scale != 1.0 {
        let plant = match config.model.take() {
            Some(m) => m,
            None => crate::youbot::reference::store_model()?,
        };
        config.model = Some(plant.with_inertia_scaled(e.plant_scale)?);
    }
    let sim = Arc::new(Mutex::new(YoubotArm::new(config)?));
    // In process there is no wire to wait for, but the emulator shares the machine: a
    // loaded machine must not time out the bring-up's EEPROM reads or a cycle. The PDU
    // timeout is 60 ms, past the stalls of a shared virtual machine (a thread goes
    // unrun for up to ~40 ms, docs/ethercat.md) and short of the injected late reply
    // (`sim::arm_fault::LATE_REPLY`, 100 ms), which stays late.
    let options = BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        eeprom_timeout: Duration::from_secs(2),
        pdu_timeout: Duration::from_millis(60),
        ..BringUpOptions::default()
    };
    let arm =
        EthercatArm::bring_up(InProcess::new(Arc::clone(&sim)), options).map_err(|source| {
            SessionError::Bus {
                stage: "the emulated arm's bring-up",
                source,
            }
        })?;
    events(Event::InOp {
        after: arm.bring_up_time,
    });
    Ok((arm, sim))
}

/// The arm on `iface` in OP with the bus's `options`, its commutation initialised.
#[cfg(target_os = "linux")]
pub(crate) fn bring_up_ethercat(
    iface: &str,
    options: BringUpOptions,
    events: &mut impl FnMut(Event),
) -> Result<EthercatArm<crate::bus::raw_socket::RawSocket>, SessionError> {
    let wire =
        crate::bus::raw_socket::RawSocket::open(iface).map_err(|source| SessionError::Socket {
            iface: iface.to_string(),
            source,
        })?;
    let mut arm = EthercatArm::bring_up(wire, options).map_err(|source| SessionError::Bus {
        stage: "the arm's bring-up",
        source,
    })?;
    events(Event::InOp {
        after: arm.bring_up_time,
    });
    events(Event::Commutating);
    if let Err(source) = arm.initialise_commutation(5000) {
        // The motors may be turning at the commutation's speed: stopped, and every
        // device to INIT, before the error goes up.
        let _ = crate::bus::ArmBus::close(arm);
        return Err(SessionError::Bus {
            stage: "the arm's commutation",
            source,
        });
    }
    Ok(arm)
}
