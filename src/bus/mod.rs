//! The arm's bus. [`arm::ArmBus`] is what a controller sees (SI units, TMCL, faults
//! as typed errors); [`ethercat::EthercatArm`] implements it with ethercrab's
//! `MainDevice` on semdyn's own I/O loop ([`io_loop`]), over a [`io_loop::Wire`]: a
//! raw socket on the real arm ([`raw_socket`]) or the emulated segment in process
//! ([`crate::sim::in_process`], which implements the wire: the bus never imports the
//! emulator). Calibration against the stops ([`calibration`]) is a separate,
//! explicit command over any [`arm::ArmBus`].

pub mod al_state;
pub mod arm;
pub mod calibration;
pub mod device;
pub mod error;
pub mod ethercat;
pub mod io_loop;
pub mod master;
pub mod probe;
#[cfg(target_os = "linux")]
pub mod raw_socket;
#[cfg(target_os = "linux")]
pub mod realtime;
pub mod spin;
pub mod state;

pub use al_state::AlState;
pub use arm::{ArmBus, DeviceFault, Recovery};
pub use device::{ArmIdentity, Device, JOINT_MODULE_NAMES, POWER_BOARD_NAMES, ProductIdentity};
pub use error::{BusError, CalibrationError, DeviceState};
pub use state::{ArmState, JointCommand, JointState};
