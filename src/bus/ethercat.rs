//! The arm over EtherCAT: ethercrab's `MainDevice` on semdyn's
//! [`IoLoop`](super::io_loop::IoLoop), over any [`Wire`] (a raw socket on the real
//! arm, the emulated segment in process).
//!
//! Bring-up ([`EthercatArm::bring_up`]): discovery to PRE-OP, the devices checked by
//! name (power board, then five joint modules; an error lists what was found) and,
//! when one is given, by SII identity ([`BringUpOptions::identity`]), OP,
//! then each joint's process-data layout chosen from its input size
//! (docs/youbot.md §"Process data") with all joints on one firmware. Commutation initialisation and clearing
//! the EtherCAT-timeout flag are explicit steps of the controller
//! ([`JointCommand::Initialise`], [`ArmBus::set_parameter`]), and so is calibration:
//! nothing moves the arm on its own.
//!
//! Every [`cycle`](ArmBus::cycle) checks that every device is in OP, the working
//! counter (every joint reads and writes: 5 + 2·5), each joint's encoder against how
//! far the joint can turn in a cycle, inputs that stop changing while a joint is
//! driven (stale process data), the joints' fault flags, and the cycle's time
//! against its budget; each is a [`BusError`] naming what failed.
//!
//! TMCL goes through the joint's raw mailbox (docs/youbot.md §"TMCL mailbox"): the 8-byte
//! request padded to the receive mailbox (SM0) written whole with FPWR, then the send
//! mailbox (SM1) polled with FPRD until its "full" bit is set and read whole.

use std::time::{Duration, Instant};

use ethercrab::subdevice_group::Op;
use ethercrab::{Command, DefaultLock, MainDevice, SubDeviceGroup, Timeouts};

use super::al_state::AlState;
use super::arm::{ArmBus, DeviceFault, Recovery};
use super::device::{ArmIdentity, Device, JOINT_MODULE_NAMES, POWER_BOARD_NAMES};
use super::error::{BusError, DeviceState};
use super::io_loop::Wire;
use super::master::Master;
use super::spin;
use super::state::{ArmState, JointCommand, JointState};
use crate::youbot::JOINT_COUNT;
use crate::youbot::modes::ControllerMode;
use crate::youbot::pdo::{INPUT_LEN_V2_00, JointFirmware, JointOutputs, OUTPUT_LEN, decode_inputs};
use crate::youbot::tmcl::{FirmwareVersion, TmclCommand, TmclReply, TmclRequest};
use crate::youbot::units::JointDrive;

/// Devices one arm group holds (power board + five joints, with room).
const MAX_DEVICES: usize = 8;
/// Process-data bytes of the group (5 × (5 + 32) with room).
const MAX_PDI: usize = 512;

/// SyncManager registers (docs/ethercat.md §"Minimum ESC behaviour", R6): SM n at 0x0800 + 8·n.
const SM_BASE: u16 = 0x0800;
/// How many times SM1 is polled for a TMCL reply (youbot_driver: 100 tries).
const MAILBOX_POLLS: u32 = 100;
/// AL control, AL status and AL status code registers (docs/ethercat.md §"Minimum ESC behaviour", R4).
pub(super) const AL_CONTROL: u16 = 0x0120;
pub(super) const AL_STATUS: u16 = 0x0130;
const AL_STATUS_CODE: u16 = 0x0134;
/// The configured address ethercrab gives the first device; the others follow.
const FIRST_ADDRESS: u16 = 0x1000;
/// AL control's error-acknowledge bit.
pub(super) const AL_ACK: u16 = 0x10;
/// Exchanges per joint not compared with the one before after a restart of the
/// checks: the first reads inputs from before the change (zeros after bring-up), the
/// second is compared with nothing trustworthy.
const UNCHECKED_AFTER_RESTART: u8 = 2;
/// How long a device may take for one state change on recovery.
const STATE_CHANGE_TIMEOUT: Duration = Duration::from_secs(5);

/// One joint's input bytes of a cycle, kept without allocating (no layout is longer
/// than firmware 2.00's).
#[derive(Clone, Copy, Debug)]
struct InputBytes {
    bytes: [u8; INPUT_LEN_V2_00],
    len: usize,
}

impl InputBytes {
    /// `bytes`, which the decoder has accepted (so at most the longest layout).
    fn new(bytes: &[u8]) -> InputBytes {
        let len = bytes.len().min(INPUT_LEN_V2_00);
        let mut kept = [0; INPUT_LEN_V2_00];
        kept[..len].copy_from_slice(&bytes[..len]);
        InputBytes { bytes: kept, len }
    }

    fn as_slice(&self) -> &[u8] {
        &self.bytes[..self.len]
    }
}

/// A device as discovery found it: its SII name and identity.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Found {
    /// The SII name.
    pub name: String,
    /// The vendor ID.
    pub vendor: u32,
    /// The product code.
    pub product: u32,
    /// The revision number.
    pub revision: u32,
    /// The serial number.
    pub serial: u32,
}

impl Found {
    pub(super) fn of<S: std::ops::Deref<Target = ethercrab::SubDevice>>(
        sd: &ethercrab::SubDeviceRef<'_, S>,
    ) -> Found {
        let id = sd.identity();
        Found {
            name: sd.name().to_string(),
            vendor: id.vendor_id,
            product: id.product_id,
            revision: id.revision,
            serial: id.serial,
        }
    }
}

/// Whether `found` is a youBot arm: a power board then five joint modules by name
/// and, with `identity`, each with the vendor, product and (where pinned) revision
/// it gives.
///
/// # Errors
/// [`BusError::Discovery`] (listing every name found) or [`BusError::Identity`]
/// (naming the first device that differs, with what it has and what was expected).
pub fn check_segment(found: &[Found], identity: Option<ArmIdentity>) -> Result<(), BusError> {
    let is = |name: &str, names: &[&str]| names.contains(&name);
    if found.len() != 1 + JOINT_COUNT
        || !is(&found[0].name, &POWER_BOARD_NAMES)
        || !found[1..].iter().all(|d| is(&d.name, &JOINT_MODULE_NAMES))
    {
        return Err(BusError::Discovery {
            found: found.iter().map(|d| d.name.clone()).collect(),
        });
    }
    let Some(expected) = identity else {
        return Ok(());
    };
    for (device, d) in Device::ALL.into_iter().zip(found) {
        let want = expected.of(device);
        if d.vendor != expected.vendor
            || d.product != want.product
            || want.revision.is_some_and(|r| r != d.revision)
        {
            return Err(BusError::Identity {
                device,
                name: d.name.clone(),
                vendor: d.vendor,
                product: d.product,
                revision: d.revision,
                expected_vendor: expected.vendor,
                expected: want,
            });
        }
    }
    Ok(())
}

/// How the arm is brought up and run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BringUpOptions {
    /// Besides the names, the SII identity every device must have; `None` (the
    /// default): names only, as the drivers do.
    pub identity: Option<ArmIdentity>,
    /// ethercrab's PDU timeout.
    pub pdu_timeout: Duration,
    /// ethercrab's EEPROM (SII) timeout: how long one SII read may take in wall time
    /// (default ethercrab's; a loaded machine running an emulated arm needs more).
    pub eeprom_timeout: Duration,
    /// ethercrab's state-transition timeout: how long a device may take to reach a
    /// state asked for (default ethercrab's, 5 s). A device whose EEPROM describes a
    /// configuration it then refuses never gets there, and bring-up fails after it.
    pub state_timeout: Duration,
    /// How long the I/O loop waits when idle.
    pub idle: Duration,
    /// A cycle's exchange longer than this is an overrun (1 ms at 1 kHz).
    pub cycle_budget: Duration,
    /// The nominal cycle period, for the encoder-jump check.
    pub cycle_period: Duration,
    /// The fastest each joint can turn (rad/s): a larger step between two cycles is
    /// an encoder jump. Default: the gears' maximum speeds of KUKA's data sheet
    /// (docs/youbot.md §"Velocity and effort limits", DynDat), with a factor 4 of margin applied in the check.
    pub max_joint_rate: [f64; JOINT_COUNT],
    /// Consecutive cycles of byte-for-byte identical inputs from a joint that is
    /// driven but reports no motion, after which its process data counts as stale
    /// (a stalled joint, e.g. against a stop, legitimately reads the same for a few
    /// cycles when its current reading is quiet). Default 50. A joint that reports
    /// a velocity fast enough to move its encoder by two ticks in a cycle is stale
    /// after [`stale_cycles_moving`](Self::stale_cycles_moving) identical reads.
    pub stale_cycles: u32,
    /// Identical reads after which a joint that reports motion is stale. Default 3:
    /// one repeat is plausible when two exchanges fall into one of the module's 1 ms
    /// update periods under cycle jitter.
    pub stale_cycles_moving: u32,
    /// How long the master spins waiting for a reply before it parks the thread
    /// ([`super::spin`]); also the I/O thread's spin before it idles. Default
    /// 200 µs; zero parks at once.
    pub spin: Duration,
}

impl BringUpOptions {
    /// ethercrab's timeouts: these options' PDU, EEPROM and state timeouts, the
    /// others ethercrab's defaults.
    pub(super) fn timeouts(&self) -> Timeouts {
        Timeouts {
            pdu: self.pdu_timeout,
            eeprom: self.eeprom_timeout,
            state_transition: self.state_timeout,
            ..Timeouts::default()
        }
    }
}

impl Default for BringUpOptions {
    fn default() -> Self {
        BringUpOptions {
            identity: None,
            pdu_timeout: Duration::from_millis(30),
            eeprom_timeout: Timeouts::default().eeprom,
            state_timeout: Timeouts::default().state_transition,
            idle: Duration::from_micros(50),
            cycle_budget: Duration::from_millis(1),
            cycle_period: Duration::from_millis(1),
            max_joint_rate: [3.531, 3.531, 5.73, 11.29, 11.57],
            stale_cycles: 50,
            stale_cycles_moving: 3,
            spin: Duration::from_micros(200),
        }
    }
}

/// How [`EthercatArm::initialise_commutation_with`] initialises the commutation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Commutation {
    /// As youbot_driver does it (docs/youbot.md §"Commutation"): the EtherCAT-timeout flag cleared on
    /// every joint (SAP 158); then on firmware 1.48 SAP 15 := 1 on each joint, on
    /// 2.00 100 motor rpm in velocity mode, until the joint reports "initialised".
    Driver,
    /// Controller mode 7 (INITIALIZE, docs/youbot.md §"Controller modes") until the flag shows.
    InitializeMode,
}

/// The motor speed youbot_driver turns a fw-2.00 joint at to commutate \[rpm\].
const DRIVER_INIT_RPM: i32 = 100;

/// One joint module: its station address, mailbox windows and unit conversions.
#[derive(Clone, Copy, Debug)]
struct JointModule {
    address: u16,
    mailbox_out: (u16, u16),
    mailbox_in: (u16, u16),
    drive: JointDrive,
}

/// The youBot arm on EtherCAT. See the [module docs](self).
pub struct EthercatArm<W: Wire + 'static> {
    // Before `md`: a group is dropped before the master it was configured with.
    group: SubDeviceGroup<MAX_DEVICES, MAX_PDI, DefaultLock, Op>,
    md: Master<W>,
    joints: [JointModule; JOINT_COUNT],
    firmware: JointFirmware,
    expected_wkc: u16,
    options: BringUpOptions,
    /// Per joint: the last cycle's ticks and input bytes, and for how many cycles in
    /// a row they have not changed.
    last: [Option<(i32, InputBytes)>; JOINT_COUNT],
    unchanged: [u32; JOINT_COUNT],
    /// The commands of the previous cycle: the inputs read now show their effect.
    previous_commands: [JointCommand; JOINT_COUNT],
    /// Per joint, how many more exchanges are not compared with the one before:
    /// after bring-up, recovery or an encoder set on purpose, the first exchange
    /// reads inputs written before the change (process data refreshes the inputs one
    /// exchange late).
    unchecked: [u8; JOINT_COUNT],
    /// How long bring-up took (discovery to OP).
    pub bring_up_time: Duration,
}

impl<W: Wire + 'static> std::fmt::Debug for EthercatArm<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EthercatArm")
            .field("firmware", &self.firmware)
            .field("joints", &self.joints)
            .field("io", self.md.io_stats())
            .finish_non_exhaustive()
    }
}

impl<W: Wire + 'static> EthercatArm<W> {
    /// Brings the arm on `wire` up to OP: see the [module docs](self).
    pub fn bring_up(wire: W, options: BringUpOptions) -> Result<EthercatArm<W>, BusError> {
        let md = Master::start(wire, options.timeouts(), options.idle, options.spin)?;
        let start = Instant::now();
        let group = discover(&md, options.spin)?;
        let found: Vec<Found> = group.iter(&md).map(|sd| Found::of(&sd)).collect();
        check_segment(&found, options.identity)?;
        let mut joints = Vec::with_capacity(JOINT_COUNT);
        for (k, sd) in group.iter(&md).skip(1).enumerate() {
            let address = sd.configured_address();
            let (mailbox_out, mailbox_in) = mailboxes(&md, address, options.spin)?;
            joints.push(JointModule {
                address,
                mailbox_out,
                mailbox_in,
                drive: JointDrive::ARM[k],
            });
        }
        let group = guarded(&md, options.spin, "the way to OP", || {
            spin::block_on(group.into_op(&md), options.spin)
        })?;
        let bring_up_time = start.elapsed();
        // The layout from each joint's input size, one firmware for all.
        let mut firmware = None;
        let mut expected_wkc = 0u16;
        for (k, sd) in group.iter(&md).enumerate() {
            let io = sd.io_raw();
            let (inputs, outputs) = (io.inputs().len(), io.outputs().len());
            expected_wkc += u16::from(inputs > 0) + 2 * u16::from(outputs > 0);
            if k == 0 {
                continue;
            }
            let joint = k;
            let f = JointFirmware::from_input_len(inputs)
                .map_err(|error| BusError::Layout { joint, error })?;
            if outputs != OUTPUT_LEN {
                return Err(BusError::Layout {
                    joint,
                    error: crate::youbot::pdo::PdoError::OutputLen { got: outputs },
                });
            }
            match firmware {
                None => firmware = Some(f),
                Some(expected) if expected != f => {
                    return Err(BusError::MixedFirmware {
                        joint,
                        expected,
                        got: f,
                    });
                }
                Some(_) => {}
            }
        }
        let joints: [JointModule; JOINT_COUNT] = joints
            .try_into()
            .map_err(|_| BusError::Discovery { found: Vec::new() })?;
        let mut arm = EthercatArm {
            group,
            md,
            joints,
            firmware: firmware.unwrap_or(JointFirmware::V1_48),
            expected_wkc,
            options,
            last: Default::default(),
            unchanged: [0; JOINT_COUNT],
            previous_commands: [JointCommand::Stop; JOINT_COUNT],
            unchecked: [UNCHECKED_AFTER_RESTART; JOINT_COUNT],
            bring_up_time,
        };
        // One exchange with the motors stopped: the first reads the input image as it
        // was before the devices wrote it (zeros), so the caller's first cycle reads
        // the joints' own inputs.
        arm.stop_exchange()?;
        Ok(arm)
    }

    /// Initialises the commutation of every joint that does not report it done, as
    /// youbot_driver does ([`Commutation::Driver`]). See
    /// [`initialise_commutation_with`](Self::initialise_commutation_with).
    pub fn initialise_commutation(&mut self, max_cycles: usize) -> Result<usize, BusError> {
        self.initialise_commutation_with(Commutation::Driver, max_cycles)
    }

    /// Initialises the commutation of every joint that does not report it done
    /// (needed before current control, docs/youbot.md §"Commutation"), the others held stopped,
    /// cycling until all report "initialised" (flag 0x8000) or `max_cycles` have
    /// passed. Returns the cycles it took. The joints may move during
    /// initialisation, so this is an explicit step, never done by bring-up.
    pub fn initialise_commutation_with(
        &mut self,
        method: Commutation,
        max_cycles: usize,
    ) -> Result<usize, BusError> {
        use crate::youbot::tmcl::axis;
        let initialised = crate::youbot::flags::ErrorFlags::MODULE_INITIALIZED;
        if method == Commutation::Driver {
            // youbot_driver clears the EtherCAT-timeout flag first.
            for joint in 1..=JOINT_COUNT {
                self.set_parameter(joint, axis::CLEAR_MOTOR_CONTROLLER_TIMEOUT_FLAG, 1)?;
            }
        }
        let stop = [JointCommand::Stop; JOINT_COUNT];
        // Inputs can be an exchange old (the emulator writes them after each frame):
        // the flags are judged on the second read.
        let _ = self.cycle(&stop)?;
        let mut state = self.cycle(&stop)?;
        let pending = |state: &ArmState| -> Vec<usize> {
            (0..JOINT_COUNT)
                .filter(|&j| !state.joints[j].flags.contains(initialised))
                .collect()
        };
        if method == Commutation::Driver && self.firmware == JointFirmware::V1_48 {
            for j in pending(&state) {
                self.set_parameter(j + 1, axis::INITIALIZE_JOINT, 1)?;
            }
        }
        for k in 0..max_cycles {
            let waiting = pending(&state);
            if waiting.is_empty() {
                let _ = self.cycle(&stop)?;
                return Ok(k);
            }
            let mut commands = stop;
            for j in waiting {
                commands[j] = match (method, self.firmware) {
                    (Commutation::InitializeMode, _) => JointCommand::Initialise,
                    (Commutation::Driver, JointFirmware::V1_48) => JointCommand::Stop,
                    // 100 motor rpm in velocity mode until the flag shows.
                    (Commutation::Driver, JointFirmware::V2_00) => JointCommand::Velocity(
                        self.joints[j].drive.rpm_to_rad_per_s(DRIVER_INIT_RPM),
                    ),
                };
            }
            state = self.cycle(&commands)?;
        }
        let joint = pending(&state).first().map_or(1, |j| j + 1);
        Err(BusError::NotInitialised {
            joint,
            cycles: max_cycles,
        })
    }

    /// The AL status register of the device at `address`: state and error bit.
    fn al_status(&self, address: u16) -> Result<(AlState, bool), BusError> {
        let status: u16 = spin::block_on(
            Command::fprd(address, AL_STATUS).receive(&self.md),
            self.options.spin,
        )?;
        Ok((AlState::from_code(status & 0x0F), status & 0x10 != 0))
    }

    /// Brings `device` at `address` from where it is up to OP, one state at a time,
    /// acknowledging its error on each request. Returns the fault it was found in, or
    /// `None` if it was in OP without error.
    fn restore_op(&self, device: Device, address: u16) -> Result<Option<DeviceFault>, BusError> {
        let (mut state, error) = self.al_status(address)?;
        if state == AlState::Op && !error {
            return Ok(None);
        }
        let code: u16 = spin::block_on(
            Command::fprd(address, AL_STATUS_CODE).receive(&self.md),
            self.options.spin,
        )?;
        let fault = DeviceFault {
            device,
            state,
            code,
        };
        let refused = |state: AlState, code: u16| BusError::Recovery {
            device,
            state,
            code,
            needs_bring_up: !matches!(state, AlState::PreOp | AlState::SafeOp | AlState::Op),
        };
        loop {
            // OP with the error bit set only needs the acknowledgement.
            let next = match state {
                AlState::PreOp => AlState::SafeOp,
                AlState::SafeOp | AlState::Op => AlState::Op,
                _ => return Err(refused(state, code)),
            };
            spin::block_on(
                Command::fpwr(address, AL_CONTROL).send(&self.md, next.code() | AL_ACK),
                self.options.spin,
            )?;
            let deadline = Instant::now() + STATE_CHANGE_TIMEOUT;
            let (now, error) = loop {
                let (now, error) = self.al_status(address)?;
                if now == next || error || Instant::now() > deadline {
                    break (now, error);
                }
                std::thread::sleep(Duration::from_millis(1));
            };
            if error || now != next {
                let code: u16 = spin::block_on(
                    Command::fprd(address, AL_STATUS_CODE).receive(&self.md),
                    self.options.spin,
                )?;
                return Err(refused(now, code));
            }
            if now == AlState::Op {
                return Ok(Some(fault));
            }
            state = now;
        }
    }

    /// One exchange with every motor stopped, its inputs not checked.
    fn stop_exchange(&mut self) -> Result<(), BusError> {
        let stop = JointOutputs::new(ControllerMode::MotorStop, 0).to_bytes();
        for sd in self.group.iter(&self.md).skip(1) {
            sd.io_raw_mut().outputs()[..OUTPUT_LEN].copy_from_slice(&stop);
        }
        let _ = spin::block_on(self.group.tx_rx(&self.md), self.options.spin)?;
        Ok(())
    }

    /// Forget what the cycle-to-cycle checks remember (after recovery, or an encoder
    /// set on purpose): the next exchanges are not compared with the old ones.
    fn restart_checks(&mut self, joint: Option<usize>) {
        let joints = match joint {
            Some(k) => k..k + 1,
            None => 0..JOINT_COUNT,
        };
        for k in joints {
            self.last[k] = None;
            self.unchanged[k] = 0;
            self.unchecked[k] = UNCHECKED_AFTER_RESTART;
        }
    }

    /// The I/O loop's counters (late or rejected replies, wire errors).
    pub fn io_stats(&self) -> &super::io_loop::IoStats {
        self.md.io_stats()
    }

    fn module(&self, joint: usize) -> Result<JointModule, BusError> {
        joint
            .checked_sub(1)
            .and_then(|k| self.joints.get(k))
            .copied()
            .ok_or(BusError::NoJoint(joint))
    }

    /// One TMCL exchange with joint `joint`: the whole reply buffer.
    fn mailbox(&mut self, joint: usize, request: &TmclRequest) -> Result<Vec<u8>, BusError> {
        let m = self.module(joint)?;
        let window = Mailbox {
            address: m.address,
            out: m.mailbox_out,
            into: m.mailbox_in,
        };
        mailbox(&self.md, window, joint, request, self.options.spin)
    }

    fn tmcl(&mut self, joint: usize, request: TmclRequest) -> Result<i32, BusError> {
        let reply = self.mailbox(joint, &request)?;
        let tmcl = |error| BusError::Tmcl { joint, error };
        TmclReply::decode(&reply)
            .map_err(tmcl)?
            .check(&request)
            .map_err(tmcl)
    }

    /// The encoder-jump and stale-input checks of joint `k` (0-based) under the
    /// command whose effect these inputs show, remembering this cycle's inputs.
    fn plausible(
        &mut self,
        k: usize,
        bytes: &[u8],
        state: &JointState,
        command: &JointCommand,
    ) -> Result<(), BusError> {
        let ticks = state.ticks;
        let joint = k + 1;
        let d = self.joints[k].drive;
        let previous = self.last[k].replace((ticks, InputBytes::new(bytes)));
        if self.unchecked[k] > 0 {
            self.unchecked[k] -= 1;
            return Ok(());
        }
        let Some((from, old)) = previous else {
            return Ok(());
        };
        let rad = (f64::from(ticks) - f64::from(from)).abs() * d.rad_per_tick();
        let limit = 4.0 * self.options.max_joint_rate[k] * self.options.cycle_period.as_secs_f64()
            + 2.0 * d.rad_per_tick();
        if rad > limit {
            return Err(BusError::EncoderJump {
                joint,
                from,
                to: ticks,
                rad,
                limit,
            });
        }
        // Inputs that do not change at all are plausible at rest; not when the joint
        // is driven (its encoder or at least its current moves).
        let driven = match *command {
            JointCommand::Velocity(w) => w != 0.0,
            JointCommand::Current(a) => a != 0.0,
            JointCommand::Torque(t) => t != 0.0,
            JointCommand::Position(target) => {
                (target - d.ticks_to_rad(ticks)).abs() > 1000.0 * d.rad_per_tick()
            }
            JointCommand::Stop | JointCommand::Initialise => false,
        };
        let repeated = old.as_slice() == bytes;
        // A joint that says it turns this fast must show a new encoder count soon.
        let ticks_per_cycle =
            state.velocity.abs() * self.options.cycle_period.as_secs_f64() * d.ticks_per_rad();
        let moving = ticks_per_cycle >= 2.0;
        self.unchanged[k] = if repeated && (driven || moving) {
            self.unchanged[k] + 1
        } else {
            0
        };
        let limit = if moving {
            self.options.stale_cycles_moving.max(2)
        } else {
            self.options.stale_cycles.max(2)
        };
        if self.unchanged[k] + 1 >= limit {
            return Err(BusError::StaleInputs {
                joint,
                cycles: self.unchanged[k] + 1,
            });
        }
        Ok(())
    }

    fn outputs(&self, k: usize, command: &JointCommand) -> Result<JointOutputs, BusError> {
        let d = &self.joints[k].drive;
        let joint = k + 1;
        let unit = |error| BusError::Command { joint, error };
        let (mode, value) = match *command {
            JointCommand::Stop => (ControllerMode::MotorStop, 0),
            JointCommand::Position(rad) => {
                (ControllerMode::Position, d.rad_to_ticks(rad).map_err(unit)?)
            }
            JointCommand::Velocity(w) => (
                ControllerMode::Velocity,
                d.rad_per_s_to_rpm(w).map_err(unit)?,
            ),
            JointCommand::Current(a) => (ControllerMode::Current, d.amps_to_ma(a).map_err(unit)?),
            JointCommand::Torque(t) => (ControllerMode::Current, d.torque_to_ma(t).map_err(unit)?),
            JointCommand::Initialise => (ControllerMode::Initialize, 0),
        };
        Ok(JointOutputs { value, mode })
    }
}

impl<W: Wire + 'static> ArmBus for EthercatArm<W> {
    fn firmware(&self) -> JointFirmware {
        self.firmware
    }

    fn cycle(&mut self, commands: &[JointCommand; JOINT_COUNT]) -> Result<ArmState, BusError> {
        // Fixed-size buffers throughout: a cycle allocates nothing.
        let mut outputs = [None; JOINT_COUNT];
        for (k, o) in outputs.iter_mut().enumerate() {
            *o = Some(self.outputs(k, &commands[k])?);
        }
        for (sd, o) in self
            .group
            .iter(&self.md)
            .skip(1)
            .zip(outputs.iter().flatten())
        {
            sd.io_raw_mut().outputs()[..OUTPUT_LEN].copy_from_slice(&o.to_bytes());
        }
        let t = Instant::now();
        let r = spin::block_on(self.group.tx_rx(&self.md), self.options.spin)?;
        let round_trip = t.elapsed();
        // A device out of OP first: it also lowers the working counter, and this
        // names it.
        for (device, &s) in Device::ALL.into_iter().zip(r.subdevice_states.iter()) {
            if s != ethercrab::SubDeviceState::Op {
                return Err(BusError::DeviceState {
                    device,
                    state: AlState::from_ethercrab(s),
                });
            }
        }
        if r.working_counter != self.expected_wkc {
            return Err(BusError::WorkingCounter {
                expected: self.expected_wkc,
                got: r.working_counter,
            });
        }
        let mut joints = [None; JOINT_COUNT];
        let mut inputs = [[0u8; INPUT_LEN_V2_00]; JOINT_COUNT];
        let mut input_len = [0; JOINT_COUNT];
        for (k, sd) in self
            .group
            .iter(&self.md)
            .skip(1)
            .enumerate()
            .take(JOINT_COUNT)
        {
            let io = sd.io_raw();
            let i =
                decode_inputs(io.inputs(), self.firmware).map_err(|error| BusError::Layout {
                    joint: k + 1,
                    error,
                })?;
            // Decoded, so no longer than the longest layout.
            input_len[k] = io.inputs().len();
            inputs[k][..input_len[k]].copy_from_slice(io.inputs());
            let d = &self.joints[k].drive;
            joints[k] = Some(JointState {
                ticks: i.actual_position,
                position: d.ticks_to_rad(i.actual_position),
                velocity: d.rpm_to_rad_per_s(i.actual_velocity),
                current: d.ma_to_amps(i.actual_current),
                torque: d.ma_to_torque(i.actual_current),
                flags: i.error_flags,
            });
        }
        let found = joints.iter().flatten().count();
        if found != JOINT_COUNT {
            return Err(BusError::GroupIncomplete { found });
        }
        let joints = joints.map(|j| j.unwrap_or_default());
        // The inputs of this frame were written before the firmware saw this
        // cycle's outputs: they show the previous cycle's commands at work.
        let driving = std::mem::replace(&mut self.previous_commands, *commands);
        for (k, bytes) in inputs.iter().enumerate() {
            self.plausible(k, &bytes[..input_len[k]], &joints[k], &driving[k])?;
        }
        let state = ArmState {
            joints,
            working_counter: r.working_counter,
            round_trip,
        };
        if let Some(k) = state.joints.iter().position(|j| j.flags.has_fault()) {
            return Err(BusError::JointFault {
                joint: k + 1,
                flags: state.joints[k].flags.faults(),
                state: Box::new(state),
            });
        }
        if round_trip > self.options.cycle_budget {
            return Err(BusError::Overrun {
                took: round_trip,
                budget: self.options.cycle_budget,
            });
        }
        Ok(state)
    }

    fn get_parameter(&mut self, joint: usize, parameter: u8) -> Result<i32, BusError> {
        self.tmcl(joint, TmclRequest::get_axis_parameter(parameter))
    }

    fn set_parameter(&mut self, joint: usize, parameter: u8, value: i32) -> Result<(), BusError> {
        let _ = self.tmcl(joint, TmclRequest::set_axis_parameter(parameter, value))?;
        // A new encoder value is a jump on purpose, not a fault.
        if parameter == crate::youbot::tmcl::axis::ACTUAL_POSITION {
            self.restart_checks(Some(joint - 1));
        }
        Ok(())
    }

    fn get_user_variable(&mut self, joint: usize, index: u8) -> Result<i32, BusError> {
        self.tmcl(
            joint,
            TmclRequest::get_global_parameter(crate::youbot::tmcl::BANK_USER_VARIABLES, index),
        )
    }

    fn set_user_variable(&mut self, joint: usize, index: u8, value: i32) -> Result<(), BusError> {
        self.tmcl(
            joint,
            TmclRequest::set_global_parameter(
                crate::youbot::tmcl::BANK_USER_VARIABLES,
                index,
                value,
            ),
        )
        .map(|_| ())
    }

    fn close(mut self) -> Result<(), BusError> {
        self.stop_exchange()?;
        // Down to INIT is always allowed (from any state, acknowledging any error):
        // one broadcast write, then every device checked.
        spin::block_on(
            Command::bwr(AL_CONTROL).send(&self.md, AlState::Init.code() | AL_ACK),
            self.options.spin,
        )?;
        let addresses: Vec<u16> = self
            .group
            .iter(&self.md)
            .map(|sd| sd.configured_address())
            .collect();
        for (device, &address) in Device::ALL.into_iter().zip(&addresses) {
            let deadline = Instant::now() + STATE_CHANGE_TIMEOUT;
            loop {
                let (state, error) = self.al_status(address)?;
                if state == AlState::Init && !error {
                    break;
                }
                if Instant::now() > deadline {
                    let code: u16 = spin::block_on(
                        Command::fprd(address, AL_STATUS_CODE).receive(&self.md),
                        self.options.spin,
                    )?;
                    return Err(BusError::Shutdown {
                        device,
                        state,
                        code,
                    });
                }
                std::thread::sleep(Duration::from_millis(1));
            }
        }
        // Dropping the I/O loop stops its thread.
        Ok(())
    }

    fn recover(&mut self) -> Result<Recovery, BusError> {
        use crate::youbot::flags::ErrorFlags;
        use crate::youbot::tmcl::axis;
        let addresses: Vec<u16> = self
            .group
            .iter(&self.md)
            .map(|sd| sd.configured_address())
            .collect();
        let mut recovery = Recovery::default();
        for (device, &address) in Device::ALL.into_iter().zip(&addresses) {
            if let Some(fault) = self.restore_op(device, address)? {
                recovery.devices.push(fault);
            }
        }
        for joint in 1..=JOINT_COUNT {
            let flags = self.get_parameter(joint, axis::ERROR_AND_STATUS)?;
            let flags = ErrorFlags::from_bits(flags as u32);
            if flags.contains(ErrorFlags::ETHERCAT_TIMEOUT) {
                self.set_parameter(joint, axis::CLEAR_MOTOR_CONTROLLER_TIMEOUT_FLAG, 1)?;
                recovery.timeouts_cleared.push(joint);
            }
            if flags.contains(ErrorFlags::I2T_EXCEEDED) {
                self.set_parameter(joint, axis::CLEAR_I2T_EXCEEDED_FLAG, 1)?;
                recovery.i2t_cleared.push(joint);
            }
        }
        // One exchange with the motors stopped, unchecked: its inputs were written
        // before the flags were cleared, so the controller's next cycle reads fresh ones.
        self.stop_exchange()?;
        self.restart_checks(None);
        self.previous_commands = [JointCommand::Stop; JOINT_COUNT];
        Ok(recovery)
    }

    fn firmware_version(&mut self, joint: usize) -> Result<FirmwareVersion, BusError> {
        let request = TmclRequest::new(
            crate::youbot::tmcl::MODULE_DRIVE,
            TmclCommand::FirmwareVersion,
            0,
            0,
            0,
        );
        let reply = self.mailbox(joint, &request)?;
        FirmwareVersion::parse(&reply).map_err(|error| BusError::Tmcl { joint, error })
    }
}

/// A joint module's mailbox windows: the receive mailbox (SM0, the master writes)
/// and the send mailbox (SM1), each (start, length), at station `address`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Mailbox {
    pub(super) address: u16,
    pub(super) out: (u16, u16),
    pub(super) into: (u16, u16),
}

/// The mailbox windows of the device at `address`, from its SM0 and SM1 registers.
pub(super) fn mailboxes(
    md: &MainDevice<'static>,
    address: u16,
    spin: Duration,
) -> Result<((u16, u16), (u16, u16)), BusError> {
    let sm = |n: u16| -> Result<(u16, u16), BusError> {
        let r: [u8; 4] = spin::block_on(Command::fprd(address, SM_BASE + 8 * n).receive(md), spin)?;
        Ok((
            u16::from_le_bytes([r[0], r[1]]),
            u16::from_le_bytes([r[2], r[3]]),
        ))
    };
    Ok((sm(0)?, sm(1)?))
}

/// One TMCL exchange through mailbox `m` of joint `joint`: the 8-byte request padded
/// to SM0 and written whole, then SM1 polled until full and read whole.
pub(super) fn mailbox(
    md: &MainDevice<'static>,
    m: Mailbox,
    joint: usize,
    request: &TmclRequest,
    spin: Duration,
) -> Result<Vec<u8>, BusError> {
    let tmcl = |error| BusError::Tmcl { joint, error };
    let mut out = vec![0u8; usize::from(m.out.1)];
    request.encode(&mut out).map_err(tmcl)?;
    let status = SM_BASE + 8 + 5;
    // A reply left over from an exchange a fault cut short would be read as this
    // one's: empty the send mailbox first.
    let full = || -> Result<bool, BusError> {
        let s: u8 = spin::block_on(Command::fprd(m.address, status).receive(md), spin)?;
        Ok(s & 0x08 != 0)
    };
    let read = || -> Result<Vec<u8>, BusError> {
        let reply = spin::block_on(
            Command::fprd(m.address, m.into.0).receive_slice(md, m.into.1),
            spin,
        )?;
        Ok(reply.to_vec())
    };
    if full()? {
        let _ = read()?;
    }
    // The whole SM0 written: its last byte hands the request to the firmware; WKC
    // 0 means the mailbox was still full.
    let _ = spin::block_on(
        Command::fpwr(m.address, m.out.0).send_receive_slice(md, &out[..]),
        spin,
    )?;
    for _ in 0..MAILBOX_POLLS {
        if full()? {
            return read();
        }
    }
    Err(BusError::MailboxTimeout {
        joint,
        polls: MAILBOX_POLLS,
    })
}

/// Runs one of ethercrab's steps that read the devices' EEPROMs, with a panic in it
/// caught and returned as [`BusError::Master`]: a device's EEPROM is input like any
/// other (ethercrab 0.7.1 overflows a word address on categories that run past the
/// image's end, `src/subdevice/eeprom.rs` and `src/eeprom/mod.rs`; found by the
/// `bring_up` fuzz target). The default panic hook still prints the message; with
/// `panic = "abort"` nothing can be caught.
pub(super) fn guarded<T>(
    md: &MainDevice<'static>,
    spin: Duration,
    during: &'static str,
    step: impl FnOnce() -> Result<T, ethercrab::error::Error>,
) -> Result<T, BusError> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(step)) {
        Ok(Err(ethercrab::error::Error::Timeout(
            ethercrab::error::TimeoutError::StateTransition,
        ))) => Err(BusError::StateTimeout {
            during,
            devices: device_states(md, spin),
        }),
        Ok(r) => r.map_err(BusError::from),
        Err(panic) => Err(BusError::Master {
            during,
            message: panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_string()))
                .unwrap_or_default(),
        }),
    }
}

/// Every device's AL status and code, by the configured addresses ethercrab gives
/// in chain order (0x1000 on), up to the first that does not answer.
fn device_states(md: &MainDevice<'static>, spin: Duration) -> Vec<DeviceState> {
    let mut devices = Vec::new();
    for position in 0..MAX_DEVICES as u16 {
        let address = FIRST_ADDRESS + position;
        let read =
            |register| spin::block_on(Command::fprd(address, register).receive::<u16>(md), spin);
        let (Ok(status), Ok(code)) = (read(AL_STATUS), read(AL_STATUS_CODE)) else {
            break;
        };
        devices.push(DeviceState {
            position,
            state: AlState::from_code(status & 0x0F),
            error: status & 0x10 != 0,
            code,
        });
    }
    devices
}

/// Discovery: every device found, its EEPROM read, the group in PRE-OP ([`guarded`]).
pub(super) fn discover(
    md: &MainDevice<'static>,
    spin: Duration,
) -> Result<
    SubDeviceGroup<MAX_DEVICES, MAX_PDI, DefaultLock, ethercrab::subdevice_group::PreOp>,
    BusError,
> {
    guarded(md, spin, "discovery", || {
        spin::block_on(
            md.init_single_group::<MAX_DEVICES, MAX_PDI>(ethercrab::std::ethercat_now),
            spin,
        )
    })
}
