//! What the bus found wrong: [`BusError`], each variant naming the joint or device,
//! and the cause of a failed calibration.

use std::time::Duration;

use super::al_state::AlState;
use super::device::{Device, JOINT_MODULE_NAMES, POWER_BOARD_NAMES};
use super::state::ArmState;
use crate::youbot::flags::ErrorFlags;
use crate::youbot::pdo::{JointFirmware, PdoError};
use crate::youbot::tmcl::TmclError;
use crate::youbot::units::UnitError;

/// What the bus found wrong. Every variant names the joint (1..=5) or device.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BusError {
    /// The devices found are not a youBot arm.
    #[error("not a youBot arm: expected a power board ({}) then five joint modules ({}); found {}", POWER_BOARD_NAMES.join(" or "), JOINT_MODULE_NAMES.join(" or "), found_list(.found))]
    Discovery {
        /// The devices found, in chain order.
        found: Vec<String>,
    },
    /// A device has the right name but not the identity the arm was expected to have
    /// ([`BringUpOptions::identity`](super::ethercat::BringUpOptions::identity)).
    #[error(
        "{device} ({name}) has vendor {vendor:#010x} product {product} revision {revision}, expected vendor {expected_vendor:#010x} product {}{}",
        expected.product,
        expected.revision.map_or(String::new(), |r| format!(" revision {r}"))
    )]
    Identity {
        /// The device.
        device: Device,
        /// Its SII name.
        name: String,
        /// Its vendor ID.
        vendor: u32,
        /// Its product code.
        product: u32,
        /// Its revision number.
        revision: u32,
        /// The expected vendor ID.
        expected_vendor: u32,
        /// The expected product code and revision.
        expected: crate::bus::device::ProductIdentity,
    },
    /// A joint's process data is not a layout we know.
    #[error("joint {joint}: {error}")]
    Layout {
        /// The joint.
        joint: usize,
        /// The layout error.
        error: PdoError,
    },
    /// The joints run different firmware.
    #[error(
        "joint {joint} runs firmware {got:?}, joint 1 {expected:?}: every joint must run the same"
    )]
    MixedFirmware {
        /// The joint.
        joint: usize,
        /// Joint 1's.
        expected: JointFirmware,
        /// This joint's.
        got: JointFirmware,
    },
    /// A cycle's working counter is not what every device answering gives.
    #[error("working counter {got}, expected {expected}: a device did not take part in the cycle")]
    WorkingCounter {
        /// Expected.
        expected: u16,
        /// Got.
        got: u16,
    },
    /// A device left OP.
    #[error("{device} is in {state}, not OP")]
    DeviceState {
        /// The device.
        device: Device,
        /// Its state as the cycle reported it.
        state: AlState,
    },
    /// A joint reports a fault.
    #[error("joint {joint} reports {flags}")]
    JointFault {
        /// The joint.
        joint: usize,
        /// The fault flags set.
        flags: ErrorFlags,
        /// The state read in the cycle that reported it.
        state: Box<ArmState>,
    },
    /// A joint's encoder moved further in one cycle than the joint can turn.
    #[error(
        "joint {joint}: the encoder jumped from {from} to {to} ticks in one cycle ({rad:.4} rad; at most {limit:.4} rad is possible)"
    )]
    EncoderJump {
        /// The joint.
        joint: usize,
        /// Ticks in the previous cycle.
        from: i32,
        /// Ticks now.
        to: i32,
        /// The jump (rad).
        rad: f64,
        /// The most the joint can turn in a cycle (rad).
        limit: f64,
    },
    /// A joint's inputs stayed byte for byte the same while it was commanded to move.
    #[error(
        "joint {joint}: inputs unchanged for {cycles} cycles while commanded to move (stale process data)"
    )]
    StaleInputs {
        /// The joint.
        joint: usize,
        /// Consecutive cycles with the same inputs.
        cycles: u32,
    },
    /// A joint did not report its commutation initialised in time.
    #[error("joint {joint}: commutation not initialised after {cycles} cycles")]
    NotInitialised {
        /// The joint.
        joint: usize,
        /// Cycles waited.
        cycles: usize,
    },
    /// A cycle took longer than its budget.
    #[error("cycle overrun: the exchange took {took:?}, the budget is {budget:?}")]
    Overrun {
        /// How long it took.
        took: Duration,
        /// The budget.
        budget: Duration,
    },
    /// A command could not be put into the joint's units.
    #[error("joint {joint}: {error}")]
    Command {
        /// The joint.
        joint: usize,
        /// Why.
        error: UnitError,
    },
    /// A TMCL exchange failed (refused, malformed, no reply).
    #[error("joint {joint}: TMCL: {error}")]
    Tmcl {
        /// The joint.
        joint: usize,
        /// Why.
        error: TmclError,
    },
    /// The mailbox did not answer in time.
    #[error("joint {joint}: no TMCL reply after {polls} polls")]
    MailboxTimeout {
        /// The joint.
        joint: usize,
        /// How many times SM1 was polled.
        polls: u32,
    },
    /// The EtherCAT master failed (timeouts, transitions, the wire): ethercrab's error.
    #[error("EtherCAT: {0}")]
    Ethercat(#[source] ethercrab::error::Error),
    /// The I/O loop's thread could not be started.
    #[error("EtherCAT: cannot start the I/O thread: {0}")]
    IoThread(#[source] std::io::Error),
    /// The EtherCAT master (ethercrab) panicked, caught: it happens while reading a
    /// device's EEPROM whose categories run past the end of the image (ethercrab
    /// 0.7.1 overflows a word address where overflow checks are on).
    #[error(
        "EtherCAT: the master failed during {during}: {message} (a device's EEPROM it cannot read?)"
    )]
    Master {
        /// The step ("discovery", "the way to OP").
        during: &'static str,
        /// The panic's message.
        message: String,
    },
    /// A state change ethercrab asked for did not complete within its state
    /// timeout ([`BringUpOptions::state_timeout`](super::ethercat::BringUpOptions::state_timeout)):
    /// every device's state as read back then, so that the one refusing is named.
    #[error("EtherCAT: during {during}, a state change did not complete in time: {}", state_list(.devices))]
    StateTimeout {
        /// The step ("discovery", "the way to OP").
        during: &'static str,
        /// Every device that answered, in chain order.
        devices: Vec<DeviceState>,
    },
    /// The master's frame storage was already handed to another master.
    #[error("EtherCAT: the frame storage was already split (one master per storage)")]
    FrameStorageTaken,
    /// The group's inputs held fewer joints than the arm has.
    #[error("EtherCAT: the group's inputs hold {found} joints, the arm has 5")]
    GroupIncomplete {
        /// How many joints the inputs held.
        found: usize,
    },
    /// No joint with this number.
    #[error("no joint {0}: the arm's joints are 1 to 5")]
    NoJoint(usize),
    /// A device that left OP could not be brought back.
    #[error(
        "cannot bring {device} back to OP: it is in {state} (AL status code {code:#06x}){hint}",
        hint = if *.needs_bring_up { "; its configuration is gone, bring the arm up again" } else { "" }
    )]
    Recovery {
        /// The device.
        device: Device,
        /// The state it is in.
        state: AlState,
        /// Its AL status code (0x001B: SM watchdog).
        code: u16,
        /// It fell to INIT (or BOOT), which drops the SyncManager and FMMU
        /// configuration: only a new bring-up restores it.
        needs_bring_up: bool,
    },
    /// A device did not go to INIT when the session was closed.
    #[error("{device} did not go to INIT on close: it is in {state} (AL status code {code:#06x})")]
    Shutdown {
        /// The device.
        device: Device,
        /// The state it stayed in.
        state: AlState,
        /// Its AL status code.
        code: u16,
    },
    /// Calibration failed on a joint.
    #[error("joint {joint}: calibration failed: {error}")]
    Calibration {
        /// The joint.
        joint: usize,
        /// What failed.
        error: CalibrationError,
    },
}

fn found_list(found: &[String]) -> String {
    if found.is_empty() {
        "no device".to_string()
    } else {
        found.join(", ")
    }
}

/// A device's AL status as read back by position ([`BusError::StateTimeout`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DeviceState {
    /// Its position in the chain, 0 first after the master.
    pub position: u16,
    /// The state it is in.
    pub state: AlState,
    /// Its AL status error indication: it refused the state asked for.
    pub error: bool,
    /// Its AL status code (0x0016: invalid mailbox configuration, 0x001D: invalid
    /// output configuration, …; ETG.1000.6 Table 11).
    pub code: u16,
}

fn state_list(devices: &[DeviceState]) -> String {
    if devices.is_empty() {
        return "no device answered".to_string();
    }
    // The devices that refused come first: they are the cause.
    let mut sorted: Vec<&DeviceState> = devices.iter().collect();
    sorted.sort_by_key(|d| !d.error);
    sorted
        .iter()
        .map(|d| {
            if d.error {
                format!(
                    "device {} refused, in {} with AL status code {:#06x}",
                    d.position, d.state, d.code
                )
            } else {
                format!("device {} in {}", d.position, d.state)
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

impl From<ethercrab::error::Error> for BusError {
    fn from(e: ethercrab::error::Error) -> Self {
        BusError::Ethercat(e)
    }
}

/// What failed in a calibration ([`BusError::Calibration`] names the joint).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrationError {
    /// [`CalibrationOptions::speed`](super::calibration::CalibrationOptions::speed) is not a positive number.
    #[error("the speed {speed} rad/s is not positive")]
    Speed {
        /// The speed given (rad/s).
        speed: f64,
    },
    /// [`CalibrationOptions::stopped_rate`](super::calibration::CalibrationOptions::stopped_rate) is not a positive number.
    #[error("the stopped rate {rate} rad/s is not positive")]
    StoppedRate {
        /// The rate given (rad/s).
        rate: f64,
    },
    /// The joint's [`CalibrationOptions::stop_current`](super::calibration::CalibrationOptions::stop_current) is not a positive number.
    #[error("the stop current {amps} A is not positive")]
    StopCurrent {
        /// The current given (A).
        amps: f64,
    },
    /// The joint's commutation is not initialised (flag "initialised" clear).
    #[error("its commutation is not initialised (initialise it first)")]
    NotInitialised,
    /// The joint found no stop within [`CalibrationOptions::max_cycles`](super::calibration::CalibrationOptions::max_cycles).
    #[error("no stop found in {cycles} cycles")]
    NoStop {
        /// The cycles run.
        cycles: usize,
    },
    /// The joint moved so far off the stop while settling that the encoder value
    /// that makes the stop read 0 does not fit the encoder register.
    #[error("moved {ticks} ticks off the stop while settling")]
    MovedOffStop {
        /// How far it moved (ticks).
        ticks: i64,
    },
}
