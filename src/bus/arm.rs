//! What a controller sees of the arm, whatever carries it ([`ArmBus`]): one cycle of
//! commands and state ([`state`](super::state)), TMCL parameters, and recovery from a
//! device that left OP. The faults are [`BusError`]s ([`error`](super::error)).

use super::al_state::AlState;
use super::device::Device;
use super::error::BusError;
use super::state::{ArmState, JointCommand};
use crate::youbot::JOINT_COUNT;
use crate::youbot::pdo::JointFirmware;
use crate::youbot::tmcl::FirmwareVersion;

/// A device found out of OP (or with its AL error indication set) by
/// [`ArmBus::recover`], and brought back.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeviceFault {
    /// The device.
    pub device: Device,
    /// The state it was in.
    pub state: AlState,
    /// Its AL status code (0x001B: SM watchdog, i.e. the bus was silent).
    pub code: u16,
}

/// What [`ArmBus::recover`] found and did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Recovery {
    /// Devices that were out of OP, now back in OP.
    pub devices: Vec<DeviceFault>,
    /// Joints (1..=5) that reported the EtherCAT-timeout flag, now cleared by SAP 158.
    pub timeouts_cleared: Vec<usize>,
    /// Joints (1..=5) that reported I²t exceeded, now cleared by SAP 29 (a motor
    /// still too hot exceeds it again at once: the module's own I²t sum decides).
    pub i2t_cleared: Vec<usize>,
}

impl Recovery {
    /// Whether nothing needed recovering.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.devices.is_empty() && self.timeouts_cleared.is_empty() && self.i2t_cleared.is_empty()
    }
}

/// The arm over some bus: one cycle at a time, plus the joints' TMCL parameters.
/// Bring-up is the implementation's constructor
/// ([`EthercatArm::bring_up`](super::ethercat::EthercatArm::bring_up)).
pub trait ArmBus {
    /// The joints' firmware generation (from their process-data size).
    fn firmware(&self) -> JointFirmware;
    /// One cycle: the commands out, the joints' states in, every fault checked.
    fn cycle(&mut self, commands: &[JointCommand; JOINT_COUNT]) -> Result<ArmState, BusError>;
    /// A TMCL axis parameter of joint `joint` (1..=5).
    fn get_parameter(&mut self, joint: usize, parameter: u8) -> Result<i32, BusError>;
    /// Sets a TMCL axis parameter of joint `joint` (1..=5).
    fn set_parameter(&mut self, joint: usize, parameter: u8, value: i32) -> Result<(), BusError>;
    /// Joint `joint`'s firmware version, by TMCL.
    fn firmware_version(&mut self, joint: usize) -> Result<FirmwareVersion, BusError>;
    /// A user variable of joint `joint` (TMCL global parameter bank 2; index 16 is
    /// youbot_driver's "calibrated" mark, docs/youbot.md §"Global parameters and the gripper").
    fn get_user_variable(&mut self, joint: usize, index: u8) -> Result<i32, BusError>;
    /// Sets a user variable of joint `joint` (indices below 16 need SAP 248 first).
    fn set_user_variable(&mut self, joint: usize, index: u8, value: i32) -> Result<(), BusError>;
    /// After a bus silence or a device leaving OP: every device out of OP has its AL
    /// error acknowledged and is brought back to OP, and every joint reporting the
    /// EtherCAT-timeout flag has it cleared (SAP 158, docs/youbot.md §"Status flags"),
    /// and the I²t-exceeded flag (SAP 29). The joints stay
    /// stopped until the next command; the checks that compare one cycle with the
    /// previous start afresh. Never called by the bus on its own: the controller
    /// decides whether it is safe to go on.
    fn recover(&mut self) -> Result<Recovery, BusError>;
    /// Ends the session: the motors get one last stop command, every device goes
    /// to INIT (its outputs off), and the bus is released.
    fn close(self) -> Result<(), BusError>
    where
        Self: Sized;
}
