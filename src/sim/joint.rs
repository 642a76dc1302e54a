//! [`JointModule`]: a model of the TMCM-1610 joint firmware behind one emulated ESC
//! (docs/youbot.md §"EtherCAT devices and timing", docs/youbot.md §"TMCL axis parameters",
//! docs/ethercat.md §"youBot joint modules on the bus"), implementing [`Firmware`].
//!
//! The module reads its joint's state from a [`JointPort`] (raw convention, rad and
//! rad/s) and writes back the motor current it drives (A, joint direction,
//! docs/youbot.md §"Unit conversions"). The arm shares one [`Plant`](super::plant::Plant) between five modules
//! through [`PlantPort`](super::plant::PlantPort); [`SingleInertia`] is a one-joint
//! stand-in for unit tests.
//!
//! Everything inside the module is motor-side, as on the real controller: encoder
//! ticks, motor rpm and mA, with no gear ratio and no direction inversion
//! (docs/youbot.md §"Process data").
//! The joint's [`JointDrive`] converts at the port.
//!
//! # Timing
//!
//! - [`Firmware::cycle`] (one process-data exchange) latches the outputs and writes
//!   the inputs from the present state. It does not run the control law.
//! - [`Firmware::advance`] (the virtual clock moved by `dt`) runs the timers
//!   (initialisation, EtherCAT timeout, I²t) and then **one step of the control law**,
//!   whose current is held until the next `advance` (zero-order hold). The position
//!   and velocity PIDs of the real controller run every 1 ms (parameter 133,
//!   docs/youbot.md §"EtherCAT devices and timing"), so callers advance in steps of 1 ms; [`YoubotArm`](super::YoubotArm) does.
//!
//! # Model (assumptions marked)
//!
//! - **Current** (assumption): the module drives the demanded current in whole
//!   multiples of [`JointConfig::current_step_ma`] (default 1 mA, the process data's
//!   unit), clamped to the maximum (parameter 6); the loop's lag, if any, is the
//!   plant's ([`PlantConfig::current_time_constant`](super::plant::PlantConfig::current_time_constant)).
//! - **Encoder**: the reported position is the motor-side angle in whole ticks,
//!   quantised to [`JointConfig::encoder_counts`] per revolution, plus a seeded
//!   pseudo-random whole number of ticks within ±[`JointConfig::encoder_noise_ticks`]
//!   redrawn every control step (default none).
//! - **Command delay**: a command takes effect [`JointConfig::command_delay`] process
//!   data cycles after the one that carried it (default 0: the exchange's own cycle
//!   only).
//! - **Velocity PI** (motor rpm → mA) with the TMCM-1630 scaling
//!   (docs/youbot.md §"Global parameters and the gripper", assumed to
//!   carry over to the 1610): `mA = P/256·e + I/65536·Σe`, `Σ` summed once per
//!   control step, the I term clipped to parameter 143 tenths of a percent of the
//!   maximum current. Parameters 140, 141, 143.
//! - **Position P** (ticks → rpm), `rpm = P/256·e_ticks`, limited to parameter 4
//!   (maximum positioning velocity), feeding the velocity PI. Parameter 130. The
//!   default gains (per joint, [`JointConfig::arm`]) are this model's, tuned to be
//!   stable at 1 ms on the store model's inertias (assumption; no source gives the
//!   real defaults).
//! - **Commutation initialisation**: until the module is initialised (status bit 15)
//!   it drives only in velocity mode (block commutation on the Hall sensors,
//!   assumption; mode 7 comes before current control, docs/ethercat.md §"youBot joint modules on the bus"). Mode 7 or
//!   SAP 15 := 1 (fw 1.48) initialises with the motor held at zero current; on fw 2.00
//!   running in velocity mode at ≥ 50 rpm does it, as youbot_driver's 100 rpm procedure
//!   expects (docs/youbot.md §"Commutation"). Either takes [`JointConfig::init_time`] of virtual time
//!   (assumption: 200 ms).
//! - **Over-current** (bit 0): set while a current-mode demand exceeds parameter 6; the
//!   current is clamped. Not latched (assumption). The velocity and position loops
//!   saturate at the limit silently.
//! - **I²t** (bit 17): `S` (parameter 27) follows `I²` (in mA²/1000) through a
//!   first-order filter with time constant parameter 25 (ms); when `S` exceeds
//!   parameter 26 the flag is set, parameter 28 counts, and the motor stops until SAP
//!   29 clears the flag (docs/youbot.md §"Status flags"). The scaling and the defaults (25 = 4000 ms, 26 =
//!   2500²/1000: the DynDat nominal 2.5 A held forever) are assumptions.
//! - **EtherCAT timeout** (bit 16): set when no process-data cycle happened for longer
//!   than parameter 90 ms (default 100 ms, the silence ABC's virtual joint uses,
//!   docs/youbot.md §"EtherCAT devices and timing"; 0 disables), counted from the first cycle. The motor stops, and
//!   outputs are ignored until SAP 158 clears the flag; CLE (36) clears it
//!   too.
//! - **Motor halted** (bit 4): |actual rpm| ≤ parameter 9 (default 5 rpm, assumption).
//!   **Position reached** (bit 14): position mode and |target − actual| ≤ parameter 10
//!   ticks (default 5, ABC's value, docs/youbot.md §"TMCL axis parameters").
//! - **PWM mode** (5): the duty maps linearly onto the current, ±1799 (ubx's maximum,
//!   docs/youbot.md §"Controller modes") → ± parameter 6 (assumption: no voltage model).
//! - Outputs act only in OP; in SAFE-OP, or after leaving OP, the motor stops.
//!
//! # TMCL mailbox
//!
//! Answered: SAP (5), GAP (6) on the table in [`JointModule::mailbox`], SGP/GGP (9/10)
//! on bank 2 user variables, CLE (36), firmware version (136: `1610V1.48` or
//! `1610V2.00`, the whole string, 9 bytes, in the reply buffer). Status codes:
//! 100 OK; 2 for an unknown command byte; 6 for a known command that is not modelled
//! (STAP, ROR, …) or a module address other than 0 (the gripper is not modelled);
//! 3 for an unknown parameter or a write to a read-only one / a read of a write-only
//! one (assumption: Trinamic firmware answers "wrong type" there); 4 for a motor or
//! bank number other than 0 / 2, or an out-of-range value; 8 for a write to a
//! password-protected parameter before SAP 248 (any value, assumption: the password is
//! not known) approved them. A request shorter than 8 bytes gets no reply.
//!
//! ```
//! use std::time::Duration;
//! use semdyn::bus::AlState;
//! use semdyn::sim::esc::{CycleInfo, Firmware};
//! use semdyn::sim::joint::{JointConfig, JointModule, SingleInertia};
//! use semdyn::youbot::{ArmJoint, pdo, tmcl::{self, TmclReply, TmclRequest, TmclCommand}};
//!
//! let joint = ArmJoint::J3;
//! let port = SingleInertia::new(joint, 0.02, 0.0);
//! let mut config = JointConfig::arm(joint);
//! config.initialized = true; // skip commutation initialisation
//! let mut module = JointModule::new(joint, pdo::JointFirmware::V2_00, config, Box::new(port));
//! let version = module.mailbox(&TmclRequest::new(0, TmclCommand::FirmwareVersion, 0, 0, 0).to_bytes()).unwrap();
//! assert_eq!(&version[..9], b"1610V2.00");
//! // Current mode, 500 mA, for 100 ms: the joint turns, the encoder counts.
//! let mut inputs = [0u8; 32];
//! let info = CycleInfo::new(AlState::Op, Duration::ZERO);
//! module.cycle(info, &pdo::JointOutputs::new(semdyn::youbot::ControllerMode::Current, 500).to_bytes(), &mut inputs);
//! for k in 1..=100 {
//!     module.advance(Duration::from_millis(k), Duration::from_millis(1));
//! }
//! module.cycle(info, &[0, 0, 0, 0, 3], &mut inputs);
//! let read = pdo::decode_inputs(&inputs, pdo::JointFirmware::V2_00)?;
//! assert!(read.actual_position > 0 && read.actual_current == 500);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;
use std::time::Duration;

use crate::bus::AlState;
use crate::sim::esc::{CycleInfo, Firmware};
use crate::youbot::ArmJoint;
use crate::youbot::flags::ErrorFlags;
use crate::youbot::modes::ControllerMode;
use crate::youbot::pdo::{self, InputTail, JointInputs, JointOutputs};
use crate::youbot::tmcl::{self, TmclCommand, TmclReply, TmclRequest, TmclStatus, axis};
use crate::youbot::units::{JointDrive, TICKS_PER_REVOLUTION};

/// A joint's mechanical state in the raw convention (docs/youbot.md §"Joint-angle conventions"): rad and rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MechanicalState {
    /// The raw joint angle \[rad\].
    pub position: f64,
    /// The raw joint velocity \[rad/s\].
    pub velocity: f64,
}

/// What a [`JointModule`] sees of its joint: the shared interface between the
/// firmware model and the mechanics.
pub trait JointPort: Send + fmt::Debug {
    /// The joint's present state (raw convention).
    fn state(&self) -> MechanicalState;

    /// The motor current the module drives from now on, A in the joint direction
    /// (`I = s·mA/1000`, docs/youbot.md §"Unit conversions"). Non-finite values are treated as zero.
    fn set_current(&mut self, amps: f64);

    /// Virtual time moved by `dt` after the module set its current. A port over a
    /// shared plant does nothing here (the plant's owner steps it once for all
    /// joints); a standalone port integrates itself.
    fn step(&mut self, dt: Duration) {
        let _ = dt;
    }
}

/// A one-joint mechanism for unit tests: a constant inertia with an optional constant
/// load torque, no friction and no stops, stepped by semi-implicit Euler at each
/// [`JointPort::step`].
#[derive(Debug, Clone)]
pub struct SingleInertia {
    drive: JointDrive,
    inertia: f64,
    state: MechanicalState,
    amps: f64,
    load: f64,
}

impl SingleInertia {
    /// A joint of `inertia` kg·m² at raw angle `position`, at rest, for `joint`'s
    /// drive constants (docs/youbot.md §"Joint configuration"). A non-finite or non-positive inertia becomes 1.
    #[must_use]
    pub fn new(joint: ArmJoint, inertia: f64, position: f64) -> Self {
        let inertia = if inertia.is_finite() && inertia > 0.0 {
            inertia
        } else {
            1.0
        };
        SingleInertia {
            drive: JointDrive::arm(joint),
            inertia,
            state: MechanicalState {
                position: finite_or_zero(position),
                velocity: 0.0,
            },
            amps: 0.0,
            load: 0.0,
        }
    }

    /// Adds a constant external torque \[N·m, raw direction\] (a gravity stand-in).
    #[must_use]
    pub fn with_load(mut self, torque: f64) -> Self {
        self.load = finite_or_zero(torque);
        self
    }
}

impl JointPort for SingleInertia {
    fn state(&self) -> MechanicalState {
        self.state
    }

    fn set_current(&mut self, amps: f64) {
        self.amps = finite_or_zero(amps);
    }

    fn step(&mut self, dt: Duration) {
        let h = dt.as_secs_f64();
        let tau = self.drive.amps_to_torque(self.amps) + self.load;
        self.state.velocity += h * tau / self.inertia;
        self.state.position += h * self.state.velocity;
    }
}

/// The configuration of one joint module: the power-on values of its parameters and
/// of the model's own constants. Built with [`JointConfig::arm`], then adjusted.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct JointConfig {
    /// Parameter 6, maximum motor current \[mA\]. Default 5000 (assumption; ubx caps
    /// at 8000 in software, docs/youbot.md §"Velocity and effort limits").
    pub max_current_ma: i32,
    /// Parameter 90, EtherCAT timeout \[ms\]; 0 disables. Default 100.
    pub timeout_ms: i32,
    /// Parameter 4, maximum positioning velocity \[rpm\]. Default 4000 (docs/youbot.md §"TMCL axis parameters").
    pub max_positioning_rpm: i32,
    /// Parameter 9, motor-halted velocity \[rpm\]. Default 5 (assumption).
    pub halted_rpm: i32,
    /// Parameter 10, position-reached distance \[ticks\]. Default 5 (ABC, docs/youbot.md §"TMCL axis parameters").
    pub reached_ticks: i32,
    /// Parameter 130, position P (`rpm = P/256·ticks`).
    pub position_p: i32,
    /// Parameter 140, velocity P (`mA = P/256·rpm`).
    pub velocity_p: i32,
    /// Parameter 141, velocity I (`mA = I/65536·Σrpm`).
    pub velocity_i: i32,
    /// Parameter 143, velocity I-clip, tenths of a percent of parameter 6.
    pub velocity_i_clip: i32,
    /// Parameter 25, I²t filter time constant \[ms\]. Default 4000 (assumption).
    pub thermal_time_constant_ms: i32,
    /// Parameter 26, I²t limit \[mA²/1000\]. Default 6250 (assumption, see the module
    /// docs).
    pub i2t_limit: i32,
    /// Parameter 250, encoder ticks per motor revolution. Default 4000
    /// (docs/youbot.md §"Encoder resolution").
    pub encoder_resolution: i32,
    /// Whether the module starts initialised (commutated). Default `false`, as after
    /// power-on.
    pub initialized: bool,
    /// How long commutation initialisation takes (assumption: 200 ms).
    pub init_time: Duration,
    /// The encoder value at raw angle 0. Default 0: the encoder starts calibrated
    /// (assumption; youbot_driver zeroes it at the stops, docs/youbot.md §"Calibration").
    pub encoder_offset: i32,
    /// The current reading's noise: each control step the reported current (inputs
    /// and GAP 150) is the applied one plus a deterministic pseudo-random whole
    /// number of mA in ±this. Default 0 here; [`ArmConfig`](super::ArmConfig) sets
    /// [`CURRENT_NOISE_MA`] (a real module's ADC reading is never perfectly still,
    /// which is what tells a stalled joint from frozen process data).
    pub current_noise_ma: i32,
    /// The encoder's counts per motor revolution that the reported position is
    /// quantised to, in units of [`encoder_resolution`](Self::encoder_resolution)
    /// ticks (default 4000: one tick; 1000 reports every fourth tick).
    pub encoder_counts: u32,
    /// The encoder reading's noise: each control step the reported position is the
    /// quantised one plus a pseudo-random whole number of ticks in ±this (default 0).
    pub encoder_noise_ticks: i32,
    /// Mixed into the noise generators' seeds: the same seed, the same noise.
    pub noise_seed: u32,
    /// Process-data cycles between a command's arrival and its effect, beyond the
    /// exchange's own (default 0; at most [`MAX_COMMAND_DELAY`]).
    pub command_delay: usize,
    /// The current the module drives is a whole multiple of this \[mA\] (default 1:
    /// the process data's unit).
    pub current_step_ma: i32,
    /// The limits a command is counted against ([`CommandRecord::outside_limits`]);
    /// `None` (the default) counts none.
    pub command_limits: Option<CommandLimits>,
}

/// The longest command delay a module models \[cycles\].
pub const MAX_COMMAND_DELAY: usize = 64;

/// A fault injected into a joint module ([`JointModule::inject`],
/// [`YoubotArm::inject_joint`](super::YoubotArm::inject_joint)): what the firmware
/// would report or do, each cleared the way the real module clears it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum JointFault {
    /// Over-current (flag bit 0) for this long of virtual time, as a current spike:
    /// it clears itself.
    OverCurrent(Duration),
    /// The EtherCAT timeout (bit 16, motor stopped) as if the bus had been silent;
    /// cleared by SAP 158.
    EthercatTimeout,
    /// I²t exceeded (bit 17, motor stopped); cleared by SAP 29.
    I2tExceeded,
    /// The encoder count jumps by this many ticks (a glitch of the encoder or its
    /// counter).
    EncoderJump(i32),
    /// The supply sags below the driver's minimum for this long of virtual time
    /// (the power board's under-voltage): flag bit 1, and the motor unpowered
    /// meanwhile (assumption: the driver stage cannot drive without its supply).
    UnderVoltage(Duration),
}

/// The commands a module counts as outside its limits
/// ([`CommandRecord::outside_limits`]): the emulator's check of a master's safety,
/// set by a test from the limits the master must keep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CommandLimits {
    /// The largest |current| a current-mode command may ask for \[mA\].
    pub current_ma: i32,
    /// The largest |motor velocity| a velocity-mode command may ask for \[rpm\].
    pub rpm: i32,
}

/// What a joint module was commanded over its life, as the module saw it: the
/// emulator-side record a test checks a controller's safety against.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CommandRecord {
    /// Process-data commands latched.
    pub commands: u64,
    /// The largest |current| commanded in current mode \[mA\].
    pub max_current_ma: i32,
    /// The command in force now.
    pub last: JointOutputs,
    /// Whether the module holds its motor stopped on its own whatever the command
    /// (not in OP, the EtherCAT timeout, I²t exceeded, under-voltage).
    pub motor_stopped: bool,
    /// The largest |motor velocity| commanded in velocity mode \[rpm\].
    pub max_rpm: i32,
    /// Commands latched outside [`JointConfig::command_limits`] (0 without limits).
    pub outside_limits: u64,
    /// The virtual time from which every command latched has been a safe one
    /// (velocity 0, motor stop, or no new action on a safe one); `None` while the
    /// command in force drives the motor.
    pub safe_since: Option<Duration>,
    /// The virtual time from which the module has held its motor stopped on its own
    /// ([`motor_stopped`](Self::motor_stopped)); `None` while it does not.
    pub stopped_since: Option<Duration>,
}

impl CommandRecord {
    /// Since when the joint has been in a safe state: commanded to one, or its
    /// motor stopped by the module (the earlier of the two); `None` while driven.
    #[must_use]
    pub fn safe_from(&self) -> Option<Duration> {
        match (self.safe_since, self.stopped_since) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

/// The current-reading noise of the emulated arm \[mA, ±\] (assumption: a few least
/// significant counts of the module's current measurement).
pub const CURRENT_NOISE_MA: i32 = 3;

impl JointConfig {
    /// The defaults for `joint`. The PID gains are this model's (assumption), chosen
    /// for a velocity loop of about 100 rad/s and a position loop of about 15 1/s on
    /// the store model's smallest joint inertias (J1 0.03, J2 0.1, J3 0.03, J4 0.005,
    /// J5 0.0005 kg·m²), stable at the 1 ms control step.
    #[must_use]
    pub fn arm(joint: ArmJoint) -> Self {
        let (velocity_p, velocity_i) = match joint {
            ArmJoint::J1 => (100, 1300),
            ArmJoint::J2 => (330, 4300),
            ArmJoint::J3 => (150, 2000),
            ArmJoint::J4 => (25, 330),
            ArmJoint::J5 => (4, 50),
        };
        JointConfig {
            max_current_ma: 5000,
            timeout_ms: 100,
            max_positioning_rpm: 4000,
            halted_rpm: 5,
            reached_ticks: 5,
            position_p: 60,
            velocity_p,
            velocity_i,
            velocity_i_clip: 1000,
            thermal_time_constant_ms: 4000,
            i2t_limit: 6250,
            encoder_resolution: TICKS_PER_REVOLUTION as i32,
            initialized: false,
            init_time: Duration::from_millis(200),
            encoder_offset: 0,
            current_noise_ma: 0,
            encoder_counts: TICKS_PER_REVOLUTION,
            encoder_noise_ticks: 0,
            noise_seed: 0,
            command_delay: 0,
            current_step_ma: 1,
            command_limits: None,
        }
    }
}

/// The maximum PWM duty (ubx's `PWM_VALUE_MAX`, docs/youbot.md §"Controller modes").
pub const PWM_MAX: i32 = 1799;

/// The reply address the module answers with (the TMCL host address, assumption).
pub const REPLY_ADDRESS: u8 = 2;

/// The velocity from which fw 2.00's velocity-mode initialisation counts \[rpm\]
/// (assumption; youbot_driver commands 100 rpm).
const INIT_VELOCITY_RPM: f64 = 50.0;

/// A TMCM-1610 joint module. See the [module docs](self).
#[derive(Debug)]
pub struct JointModule {
    joint: ArmJoint,
    firmware: pdo::JointFirmware,
    drive: JointDrive,
    config: JointConfig,
    port: Box<dyn JointPort>,
    /// The outputs in force (after NO_MORE_ACTION and the stop rules).
    command: JointOutputs,
    op: bool,
    now: Duration,
    last_cycle: Option<Duration>,
    /// Commutation initialisation in progress: virtual time spent so far.
    initialising: Option<Duration>,
    initialized: bool,
    timeout: bool,
    i2t_exceeded: bool,
    i2t_sum: f64,
    i2t_count: i32,
    over_current: bool,
    approved: bool,
    /// The encoder value minus the quantised joint angle.
    encoder_offset: i64,
    /// The demanded current \[mA\], motor side, and the one applied (clamped).
    target_ma: f64,
    applied_ma: f64,
    /// The velocity command of the position loop / velocity mode \[rpm\].
    target_rpm: f64,
    target_ticks: i32,
    integral: f64,
    user_variables: [i32; 256],
    pwm: i32,
    /// The current reading's noise sample \[mA\] and the generator's state.
    noise_ma: i32,
    noise_state: u32,
    /// The encoder reading's noise sample \[ticks\] and its generator's state.
    encoder_noise: i32,
    encoder_state: u32,
    /// Commands received, not yet in force ([`JointConfig::command_delay`]).
    delayed: std::collections::VecDeque<JointOutputs>,
    /// An injected over-current: virtual time it still lasts.
    forced_over_current: Duration,
    /// An injected under-voltage: virtual time it still lasts.
    under_voltage: Duration,
    record: CommandRecord,
}

impl JointModule {
    /// A module for `joint` with `firmware`'s process-data layout, over `port`.
    #[must_use]
    pub fn new(
        joint: ArmJoint,
        firmware: pdo::JointFirmware,
        config: JointConfig,
        port: Box<dyn JointPort>,
    ) -> Self {
        let drive = drive_with_resolution(joint, config.encoder_resolution)
            .unwrap_or(JointDrive::arm(joint));
        let seed = config.noise_seed;
        JointModule {
            joint,
            firmware,
            drive,
            initialized: config.initialized,
            encoder_offset: i64::from(config.encoder_offset),
            config,
            port,
            command: JointOutputs::default(),
            op: false,
            now: Duration::ZERO,
            last_cycle: None,
            initialising: None,
            timeout: false,
            i2t_exceeded: false,
            i2t_sum: 0.0,
            i2t_count: 0,
            over_current: false,
            approved: false,
            target_ma: 0.0,
            applied_ma: 0.0,
            target_rpm: 0.0,
            target_ticks: 0,
            integral: 0.0,
            user_variables: [0; 256],
            pwm: 0,
            noise_ma: 0,
            // xorshift32 must not start at 0; one seed per joint.
            noise_state: nonzero(0x9E37_79B9 ^ (joint.index() as u32 + 1) ^ seed.rotate_left(7)),
            encoder_noise: 0,
            encoder_state: nonzero(0x85EB_CA6B ^ (joint.index() as u32 + 1) ^ seed.rotate_left(13)),
            delayed: std::collections::VecDeque::with_capacity(MAX_COMMAND_DELAY + 1),
            forced_over_current: Duration::ZERO,
            under_voltage: Duration::ZERO,
            record: CommandRecord::default(),
        }
    }

    /// The joint this module drives.
    #[must_use]
    pub fn joint(&self) -> ArmJoint {
        self.joint
    }

    /// What the module was commanded so far.
    #[must_use]
    pub fn commands(&self) -> CommandRecord {
        CommandRecord {
            last: self.command,
            motor_stopped: self.holds_motor_stopped(),
            ..self.record
        }
    }

    /// Whether the module holds its motor stopped on its own, whatever the command.
    fn holds_motor_stopped(&self) -> bool {
        !self.op || self.timeout || self.i2t_exceeded || !self.under_voltage.is_zero()
    }

    /// Injects `fault` (see [`JointFault`]).
    pub fn inject(&mut self, fault: JointFault) {
        match fault {
            JointFault::UnderVoltage(d) => self.under_voltage = d,
            JointFault::OverCurrent(d) => self.forced_over_current = d,
            JointFault::EthercatTimeout => self.timeout = true,
            JointFault::I2tExceeded => self.i2t_exceeded = true,
            JointFault::EncoderJump(ticks) => self.encoder_offset += i64::from(ticks),
        }
    }

    /// The present status flags (what the inputs and GAP 156 report).
    #[must_use]
    pub fn flags(&self) -> ErrorFlags {
        let mut f = ErrorFlags::EMPTY;
        let mut set = |on: bool, bit: ErrorFlags| {
            if on {
                f = f.union(bit);
            }
        };
        let mode = self.command.mode;
        set(
            self.over_current || !self.forced_over_current.is_zero(),
            ErrorFlags::OVER_CURRENT,
        );
        set(
            self.actual_rpm().abs() <= f64::from(self.config.halted_rpm),
            ErrorFlags::MOTOR_HALTED,
        );
        set(mode == ControllerMode::Pwm, ErrorFlags::PWM_MODE);
        set(mode == ControllerMode::Velocity, ErrorFlags::VELOCITY_MODE);
        set(mode == ControllerMode::Position, ErrorFlags::POSITION_MODE);
        set(mode == ControllerMode::Current, ErrorFlags::CURRENT_MODE);
        set(
            mode == ControllerMode::Position
                && (i64::from(self.target_ticks) - i64::from(self.actual_ticks())).abs()
                    <= i64::from(self.config.reached_ticks),
            ErrorFlags::POSITION_REACHED,
        );
        set(!self.under_voltage.is_zero(), ErrorFlags::UNDER_VOLTAGE);
        set(self.initialized, ErrorFlags::MODULE_INITIALIZED);
        set(self.timeout, ErrorFlags::ETHERCAT_TIMEOUT);
        set(self.i2t_exceeded, ErrorFlags::I2T_EXCEEDED);
        f
    }

    /// The encoder value \[ticks\]: the joint angle quantised to whole ticks plus the
    /// reference offset, saturated to `i32`.
    #[must_use]
    pub fn actual_ticks(&self) -> i32 {
        let raw = self.drive.direction() * self.port.state().position * self.drive.ticks_per_rad();
        let quantum = f64::from(self.drive.ticks_per_revolution())
            / f64::from(self.config.encoder_counts.max(1));
        let counted = if quantum > 1.0 {
            (raw / quantum).round() * quantum
        } else {
            raw
        };
        // `as` saturates and maps NaN to 0: no panic on a broken state.
        saturate(counted.round() as i64 + self.encoder_offset + i64::from(self.encoder_noise))
    }

    /// The motor velocity \[rpm\], unquantised (the controller's estimate is assumed
    /// noiseless).
    fn actual_rpm(&self) -> f64 {
        finite_or_zero(
            self.drive.direction() * self.port.state().velocity * self.drive.rpm_per_rad_per_s(),
        )
    }

    /// The current applied to the motor \[mA, motor side\].
    #[must_use]
    pub fn applied_ma(&self) -> i32 {
        saturate(self.applied_ma.trunc() as i64)
    }

    /// The current as the module measures and reports it \[mA\]: the applied current
    /// plus the reading's noise ([`JointConfig::current_noise_ma`]).
    #[must_use]
    pub fn measured_ma(&self) -> i32 {
        saturate(i64::from(self.applied_ma()) + i64::from(self.noise_ma))
    }

    /// The next noise samples: uniform whole mA in ±`current_noise_ma`, whole ticks
    /// in ±`encoder_noise_ticks`.
    fn next_noise(&mut self) {
        self.noise_ma = uniform(&mut self.noise_state, self.config.current_noise_ma);
        self.encoder_noise = uniform(&mut self.encoder_state, self.config.encoder_noise_ticks);
    }

    /// The inputs as the firmware generation lays them out.
    #[must_use]
    pub fn inputs(&self) -> JointInputs {
        let actuals = [
            self.actual_ticks(),
            self.measured_ma(),
            saturate(self.actual_rpm().round() as i64),
        ];
        let tail = match self.firmware {
            pdo::JointFirmware::V1_48 => InputTail::V1_48 {
                actual_pwm: self.pwm,
            },
            pdo::JointFirmware::V2_00 => InputTail::V2_00 {
                target_position: self.target_ticks,
                target_current: saturate(self.target_ma.trunc() as i64),
                target_velocity: saturate(self.target_rpm.round() as i64),
                ramp_generator_velocity: saturate(self.target_rpm.round() as i64),
            },
        };
        JointInputs::new(actuals, self.flags(), tail)
    }

    /// Latches new outputs (mode changes reset the loops; set-reference acts at once).
    fn latch(&mut self, outputs: JointOutputs) {
        self.record.commands += 1;
        let magnitude = outputs.value.saturating_abs();
        let limits = self.config.command_limits;
        let outside = match outputs.mode {
            ControllerMode::Current => {
                self.record.max_current_ma = self.record.max_current_ma.max(magnitude);
                limits.is_some_and(|l| magnitude > l.current_ma)
            }
            ControllerMode::Velocity => {
                self.record.max_rpm = self.record.max_rpm.max(magnitude);
                limits.is_some_and(|l| magnitude > l.rpm)
            }
            _ => false,
        };
        self.record.outside_limits += u64::from(outside);
        let safe = match outputs.mode {
            ControllerMode::Velocity => outputs.value == 0,
            ControllerMode::MotorStop => true,
            ControllerMode::NoMoreAction => self.record.safe_since.is_some(),
            _ => false,
        };
        self.record.safe_since = match (safe, self.record.safe_since) {
            (false, _) => None,
            (true, Some(since)) => Some(since),
            (true, None) => Some(self.now),
        };
        let previous = self.command;
        let next = match outputs.mode {
            ControllerMode::NoMoreAction => previous,
            ControllerMode::SetPositionToReference => {
                self.set_encoder(outputs.value);
                JointOutputs::new(ControllerMode::MotorStop, 0)
            }
            _ => outputs,
        };
        if next.mode != previous.mode {
            self.integral = 0.0;
            if next.mode == ControllerMode::Initialize {
                self.start_initialising();
            }
        }
        self.command = next;
    }

    /// Starts commutation initialisation unless it is done or running.
    fn start_initialising(&mut self) {
        if !self.initialized && self.initialising.is_none() {
            self.initialising = Some(Duration::ZERO);
        }
    }

    /// Sets the encoder so that the present position reads `value`.
    fn set_encoder(&mut self, value: i32) {
        let now = i64::from(self.actual_ticks()) - self.encoder_offset;
        self.encoder_offset = i64::from(value) - now;
    }

    /// The timers, then one step of the control law over `dt`.
    fn control(&mut self, dt: Duration) {
        let h = dt.as_secs_f64();
        self.next_noise();
        self.forced_over_current = self.forced_over_current.saturating_sub(dt);
        self.under_voltage = self.under_voltage.saturating_sub(dt);
        self.record.stopped_since = match (self.holds_motor_stopped(), self.record.stopped_since) {
            (false, _) => None,
            (true, Some(since)) => Some(since),
            (true, None) => Some(self.now),
        };
        // EtherCAT timeout: silence longer than parameter 90, counted from the first
        // cycle.
        if let Some(last) = self.last_cycle
            && self.config.timeout_ms > 0
            && self.now.saturating_sub(last)
                > Duration::from_millis(u64::from(self.config.timeout_ms.unsigned_abs()))
        {
            self.timeout = true;
        }
        // Initialisation progress.
        if let Some(spent) = self.initialising {
            let spent = spent + dt;
            if spent >= self.config.init_time {
                self.initialized = true;
                self.initialising = None;
            } else {
                self.initialising = Some(spent);
            }
        }
        let limit = f64::from(self.config.max_current_ma.max(0));
        let demand = if self.holds_motor_stopped() {
            self.target_rpm = 0.0;
            0.0
        } else {
            self.demand(h, limit)
        };
        self.target_ma = demand;
        let step = f64::from(self.config.current_step_ma.max(1));
        self.applied_ma = ((demand / step).trunc() * step).clamp(-limit, limit);
        // I²t: a first-order filter of I² (mA²/1000) with parameter 25's constant.
        let tau = f64::from(self.config.thermal_time_constant_ms.max(1)) / 1000.0;
        let i2 = self.applied_ma * self.applied_ma / 1000.0;
        self.i2t_sum += (i2 - self.i2t_sum) * (h / tau).min(1.0);
        if self.i2t_sum > f64::from(self.config.i2t_limit) && !self.i2t_exceeded {
            self.i2t_exceeded = true;
            self.i2t_count = self.i2t_count.saturating_add(1);
            self.applied_ma = 0.0;
        }
        self.port
            .set_current(self.drive.direction() * self.applied_ma / 1000.0);
        self.port.step(dt);
    }

    /// The current demand \[mA\] of the mode in force.
    fn demand(&mut self, h: f64, limit: f64) -> f64 {
        let value = self.command.value;
        self.over_current = false;
        self.pwm = 0;
        match self.command.mode {
            ControllerMode::Velocity => {
                if self.firmware == pdo::JointFirmware::V2_00
                    && !self.initialized
                    && self.actual_rpm().abs() >= INIT_VELOCITY_RPM
                {
                    self.start_initialising();
                }
                self.velocity_loop(f64::from(value), limit)
            }
            _ if !self.initialized => {
                self.target_rpm = 0.0;
                0.0
            }
            ControllerMode::Position => {
                self.target_ticks = value;
                let error = f64::from(value) - f64::from(self.actual_ticks());
                let vmax = f64::from(self.config.max_positioning_rpm.max(0));
                let rpm = (f64::from(self.config.position_p) / 256.0 * error).clamp(-vmax, vmax);
                self.velocity_loop(rpm, limit)
            }
            ControllerMode::Current => {
                self.target_rpm = 0.0;
                let demand = f64::from(value);
                self.over_current = demand.abs() > limit;
                demand
            }
            ControllerMode::Pwm => {
                self.target_rpm = 0.0;
                self.pwm = value.clamp(-PWM_MAX, PWM_MAX);
                f64::from(self.pwm) / f64::from(PWM_MAX) * limit
            }
            _ => {
                let _ = h;
                self.target_rpm = 0.0;
                0.0
            }
        }
    }

    /// The velocity PI: `rpm` commanded → mA.
    fn velocity_loop(&mut self, rpm: f64, limit: f64) -> f64 {
        self.target_rpm = rpm;
        let error = rpm - self.actual_rpm();
        let ki = f64::from(self.config.velocity_i) / 65536.0;
        let clip = limit * f64::from(self.config.velocity_i_clip.clamp(0, 1000)) / 1000.0;
        if ki > 0.0 {
            self.integral = (self.integral + error).clamp(-clip / ki, clip / ki);
        }
        let p = f64::from(self.config.velocity_p) / 256.0 * error;
        (p + ki * self.integral).clamp(-limit, limit)
    }

    /// One TMCL request → reply.
    fn answer(&mut self, request: &TmclRequest) -> (TmclStatus, i32) {
        use TmclStatus::{CommandNotAvailable, InvalidValue, Ok as Done};
        if request.module != tmcl::MODULE_DRIVE {
            return (CommandNotAvailable, 0);
        }
        match request.command {
            TmclCommand::GetAxisParameter | TmclCommand::SetAxisParameter
                if request.motor != tmcl::MOTOR_JOINT =>
            {
                (InvalidValue, 0)
            }
            TmclCommand::GetAxisParameter => match self.get(request.type_number) {
                Ok(v) => (Done, v),
                Err(s) => (s, 0),
            },
            TmclCommand::SetAxisParameter => match self.set(request.type_number, request.value) {
                Ok(()) => (Done, request.value),
                Err(s) => (s, 0),
            },
            TmclCommand::GetGlobalParameter | TmclCommand::SetGlobalParameter
                if request.motor != tmcl::BANK_USER_VARIABLES =>
            {
                (InvalidValue, 0)
            }
            TmclCommand::GetGlobalParameter => {
                (Done, self.user_variables[usize::from(request.type_number)])
            }
            TmclCommand::SetGlobalParameter => {
                // Indices 0–15 of the user-variable bank are password-protected.
                if request.type_number < 16 && !self.approved {
                    return (TmclStatus::PasswordProtected, 0);
                }
                self.user_variables[usize::from(request.type_number)] = request.value;
                (Done, request.value)
            }
            TmclCommand::ClearErrorFlags => {
                self.timeout = false;
                self.i2t_exceeded = false;
                self.over_current = false;
                (Done, 0)
            }
            _ => (CommandNotAvailable, 0),
        }
    }

    /// GAP: the parameter's value, or the status that refuses it.
    fn get(&self, parameter: u8) -> Result<i32, TmclStatus> {
        let c = &self.config;
        Ok(match parameter {
            axis::TARGET_POSITION => self.target_ticks,
            axis::ACTUAL_POSITION => self.actual_ticks(),
            axis::TARGET_VELOCITY => saturate(self.target_rpm.round() as i64),
            axis::ACTUAL_VELOCITY => saturate(self.actual_rpm().round() as i64),
            axis::MAXIMUM_POSITIONING_VELOCITY => c.max_positioning_rpm,
            axis::MAXIMUM_MOTOR_CURRENT => c.max_current_ma,
            axis::MOTOR_HALTED_VELOCITY => c.halted_rpm,
            axis::POSITION_TARGET_REACHED_DISTANCE => c.reached_ticks,
            axis::RAMP_GENERATOR_SPEED => saturate(self.target_rpm.round() as i64),
            axis::INITIALIZE_JOINT => i32::from(self.initialized),
            axis::THERMAL_WINDING_TIME_CONSTANT => c.thermal_time_constant_ms,
            axis::I2T_LIMIT => c.i2t_limit,
            axis::I2T_SUM => saturate(self.i2t_sum as i64),
            axis::I2T_EXCEED_COUNTER => self.i2t_count,
            axis::MOTOR_CONTROLLER_TIMEOUT => c.timeout_ms,
            axis::POSITION_PID_P => c.position_p,
            axis::VELOCITY_PID_P => c.velocity_p,
            axis::VELOCITY_PID_I => c.velocity_i,
            axis::VELOCITY_PID_I_CLIP => c.velocity_i_clip,
            axis::ACTUAL_MOTOR_CURRENT => self.measured_ma(),
            axis::TARGET_CURRENT => saturate(self.target_ma.trunc() as i64),
            axis::ERROR_AND_STATUS => self.flags().bits() as i32,
            axis::ENCODER_RESOLUTION => c.encoder_resolution,
            // Write-only (and unknown) parameters cannot be read.
            _ => return Err(TmclStatus::WrongType),
        })
    }

    /// SAP: stores the value, or the status that refuses it.
    fn set(&mut self, parameter: u8, value: i32) -> Result<(), TmclStatus> {
        let protected = matches!(
            parameter,
            axis::MAXIMUM_MOTOR_CURRENT
                | axis::MOTOR_HALTED_VELOCITY
                | axis::THERMAL_WINDING_TIME_CONSTANT
                | axis::I2T_LIMIT
                | axis::I2T_EXCEED_COUNTER
                | axis::MOTOR_CONTROLLER_TIMEOUT
                | axis::ENCODER_RESOLUTION
        );
        if protected && !self.approved {
            return Err(TmclStatus::PasswordProtected);
        }
        let non_negative = |v: i32| {
            if v >= 0 {
                Ok(v)
            } else {
                Err(TmclStatus::InvalidValue)
            }
        };
        let c = &mut self.config;
        match parameter {
            axis::I2T_EXCEED_COUNTER => self.i2t_count = non_negative(value)?,
            axis::ACTUAL_POSITION => self.set_encoder(value),
            axis::MAXIMUM_POSITIONING_VELOCITY => c.max_positioning_rpm = non_negative(value)?,
            axis::MAXIMUM_MOTOR_CURRENT => c.max_current_ma = non_negative(value)?,
            axis::MOTOR_HALTED_VELOCITY => c.halted_rpm = non_negative(value)?,
            axis::POSITION_TARGET_REACHED_DISTANCE => c.reached_ticks = non_negative(value)?,
            axis::INITIALIZE_JOINT => match value {
                0 => {}
                1 => self.start_initialising(),
                _ => return Err(TmclStatus::InvalidValue),
            },
            axis::THERMAL_WINDING_TIME_CONSTANT => {
                c.thermal_time_constant_ms = non_negative(value)?;
            }
            axis::I2T_LIMIT => c.i2t_limit = non_negative(value)?,
            axis::CLEAR_I2T_EXCEEDED_FLAG => {
                self.i2t_exceeded = false;
                self.i2t_sum = 0.0;
            }
            axis::MOTOR_CONTROLLER_TIMEOUT => c.timeout_ms = non_negative(value)?,
            axis::POSITION_PID_P => c.position_p = non_negative(value)?,
            axis::VELOCITY_PID_P => c.velocity_p = non_negative(value)?,
            axis::VELOCITY_PID_I => c.velocity_i = non_negative(value)?,
            axis::VELOCITY_PID_I_CLIP => c.velocity_i_clip = non_negative(value)?,
            axis::CLEAR_MOTOR_CONTROLLER_TIMEOUT_FLAG => {
                self.timeout = false;
                // The silence is over: count again from now.
                self.last_cycle = self.last_cycle.map(|_| self.now);
            }
            axis::APPROVE_PROTECTED_PARAMETERS => self.approved = true,
            axis::ENCODER_RESOLUTION => {
                let drive =
                    drive_with_resolution(self.joint, value).ok_or(TmclStatus::InvalidValue)?;
                // Keep the reported position continuous across the change.
                let before = self.actual_ticks();
                self.drive = drive;
                self.config.encoder_resolution = value;
                self.set_encoder(before);
            }
            axis::TARGET_POSITION
            | axis::TARGET_VELOCITY
            | axis::ACTUAL_VELOCITY
            | axis::RAMP_GENERATOR_SPEED
            | axis::I2T_SUM
            | axis::ACTUAL_MOTOR_CURRENT
            | axis::TARGET_CURRENT
            | axis::ERROR_AND_STATUS => return Err(TmclStatus::WrongType),
            _ => return Err(TmclStatus::WrongType),
        }
        Ok(())
    }

    /// The firmware-version string (docs/youbot.md §"TMCL mailbox", command 136).
    fn version_string(&self) -> String {
        format!("1610V{}", self.firmware.version())
    }
}

impl Firmware for JointModule {
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }

    fn cycle(&mut self, info: CycleInfo, outputs: &[u8], inputs: &mut [u8]) {
        self.now = info.now;
        self.last_cycle = Some(info.now);
        self.op = info.state == AlState::Op;
        // A timeout holds the motor stopped until SAP 158: outputs are ignored.
        if self.op && !self.timeout {
            // A malformed mode byte stops the motor (assumption).
            let o = pdo::decode_outputs(outputs)
                .unwrap_or(JointOutputs::new(ControllerMode::MotorStop, 0));
            let delay = self.config.command_delay.min(MAX_COMMAND_DELAY);
            self.delayed.push_back(o);
            while self.delayed.len() > delay {
                if let Some(o) = self.delayed.pop_front() {
                    self.latch(o);
                }
            }
        } else {
            self.delayed.clear();
        }
        // The input SM's length is the SII's; a mismatch leaves it untouched.
        let _ = pdo::encode_inputs(&self.inputs(), inputs);
    }

    fn mailbox(&mut self, request: &[u8]) -> Option<Vec<u8>> {
        let head: [u8; tmcl::FRAME_LEN] = request.get(..tmcl::FRAME_LEN)?.try_into().ok()?;
        let parsed = match TmclRequest::decode(&head) {
            Ok(r) => r,
            Err(_) => {
                let reply = TmclReply {
                    reply_address: REPLY_ADDRESS,
                    module: head[0],
                    status: TmclStatus::InvalidCommand,
                    command: head[1],
                    value: 0,
                };
                return Some(reply.to_bytes().to_vec());
            }
        };
        if parsed.command == TmclCommand::FirmwareVersion && parsed.module == tmcl::MODULE_DRIVE {
            return Some(self.version_string().into_bytes());
        }
        let (status, value) = self.answer(&parsed);
        Some(
            TmclReply::answer(&parsed, REPLY_ADDRESS, status, value)
                .to_bytes()
                .to_vec(),
        )
    }

    fn al_state_changed(&mut self, _from: AlState, to: AlState) {
        if to != AlState::Op {
            self.op = false;
            self.command = JointOutputs::new(ControllerMode::MotorStop, 0);
        }
    }

    fn advance(&mut self, now: Duration, dt: Duration) {
        self.now = now;
        self.control(dt);
    }
}

/// The arm drive of `joint` with another encoder resolution, if it is positive.
fn drive_with_resolution(joint: ArmJoint, resolution: i32) -> Option<JointDrive> {
    let arm = JointDrive::arm(joint);
    let tpr = u32::try_from(resolution).ok()?;
    let denominator = (1.0 / arm.gear_ratio()).round() as u32;
    JointDrive::new(
        joint,
        1,
        denominator,
        tpr,
        arm.torque_constant(),
        arm.is_inverted(),
    )
}

/// `x` unless it is 0 (xorshift32 stays at 0 forever).
const fn nonzero(x: u32) -> u32 {
    if x == 0 { 1 } else { x }
}

/// The next xorshift32 value of `state` as a whole number uniform in ±`n` (0 for
/// `n ≤ 0`, the state then untouched).
fn uniform(state: &mut u32, n: i32) -> i32 {
    if n <= 0 {
        return 0;
    }
    let mut x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    let span = 2 * n.unsigned_abs() + 1;
    (x % span) as i32 - n
}

/// An `i64` saturated into `i32`.
fn saturate(v: i64) -> i32 {
    v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
}

/// `x`, or 0 when it is NaN or infinite.
fn finite_or_zero(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn module(joint: ArmJoint) -> JointModule {
        let mut config = JointConfig::arm(joint);
        config.initialized = true;
        let port = SingleInertia::new(joint, 0.05, 0.0);
        JointModule::new(joint, pdo::JointFirmware::V1_48, config, Box::new(port))
    }

    fn op(now: u64) -> CycleInfo {
        CycleInfo::new(AlState::Op, Duration::from_millis(now))
    }

    #[test]
    fn malformed_mailbox_requests_never_panic() {
        let mut m = module(ArmJoint::J2);
        assert_eq!(m.mailbox(&[0, 6, 1]), None, "short: no reply");
        for cmd in 0..=255u8 {
            let reply = m.mailbox(&[0, cmd, 255, 7, 0xFF, 0xFF, 0xFF, 0xFF]);
            assert!(reply.is_some_and(|r| r.len() >= 8));
        }
        // Malformed outputs (mode byte 9) stop the motor; NaN in the port is zero.
        let mut inputs = [0u8; 20];
        m.cycle(op(0), &[1, 0, 0, 0, 9], &mut inputs);
        m.port.set_current(f64::NAN);
        m.advance(Duration::from_millis(1), Duration::from_millis(1));
        assert_eq!(m.applied_ma(), 0);
    }

    #[test]
    fn i2t_trips_stops_the_motor_and_sap_29_clears_it() {
        let mut m = module(ArmJoint::J3);
        let mut inputs = [0u8; 20];
        m.cycle(
            op(0),
            &JointOutputs::new(ControllerMode::Current, 4000).to_bytes(),
            &mut inputs,
        );
        let mut tripped = None;
        for k in 1..=4000u64 {
            // Keep the process data alive.
            m.cycle(op(k), &[0, 0, 0, 0, 3], &mut inputs);
            m.advance(Duration::from_millis(k), Duration::from_millis(1));
            if tripped.is_none() && m.flags().contains(ErrorFlags::I2T_EXCEEDED) {
                tripped = Some(k);
            }
        }
        // 4 A against the 2.5 A limit through a 4 s filter: trips after about 2 s.
        let k = tripped.expect("I²t exceeded");
        assert!((1500..3000).contains(&k), "{k} ms");
        assert_eq!(m.applied_ma(), 0);
        assert_eq!(m.get(axis::I2T_EXCEED_COUNTER), Ok(1));
        let clear = TmclRequest::set_axis_parameter(axis::CLEAR_I2T_EXCEEDED_FLAG, 0);
        let reply = TmclReply::decode(&m.mailbox(&clear.to_bytes()).unwrap()).unwrap();
        assert_eq!(reply.status, TmclStatus::Ok);
        m.advance(Duration::from_millis(4001), Duration::from_millis(1));
        assert!(!m.flags().contains(ErrorFlags::I2T_EXCEEDED));
        assert_eq!(m.applied_ma(), 4000);
    }

    #[test]
    fn velocity_mode_on_one_inertia_settles() {
        let mut m = module(ArmJoint::J1);
        let mut inputs = [0u8; 20];
        m.cycle(
            op(0),
            &JointOutputs::new(ControllerMode::Velocity, -1000).to_bytes(),
            &mut inputs,
        );
        for k in 1..=500u64 {
            m.cycle(op(k), &[0, 0, 0, 0, 3], &mut inputs);
            m.advance(Duration::from_millis(k), Duration::from_millis(1));
        }
        assert!((m.actual_rpm() + 1000.0).abs() < 5.0, "{}", m.actual_rpm());
        // −1000 motor rpm on the inverted J1 is positive raw velocity.
        assert!(m.port.state().velocity > 0.0);
    }
}
