//! Simulation of the hardware semdyn drives, for tests and CI without a robot.
//!
//! - [`arm_fault`]: [`ArmFault`], every fault the emulated arm can show, by name.
//! - [`esc`]: the EtherCAT slave controller emulator (frames in, frames out) and the
//!   emulated youBot arm segment.
//! - [`in_process`]: [`InProcess`](in_process::InProcess), an emulated segment as the
//!   bus's [`Wire`](crate::bus::io_loop::Wire) in the same process.
//! - [`joint`]: [`JointModule`], the TMCM-1610 joint firmware model behind an ESC, and
//!   [`JointPort`], its interface to the mechanics.
//! - [`plant`]: [`Plant`], the arm's rigid-body dynamics on virtual time.
//! - [`serve`]: an emulated segment served on a wire to a master in another process.
//! - [`youbot_segment`]: [`YoubotArm`], the segment of five joint modules over one
//!   shared plant.

pub mod arm_fault;
pub mod esc;
pub mod in_process;
pub mod joint;
pub mod plant;
pub mod serve;
pub mod youbot_segment;

/// Anything that answers EtherCAT frames in place, as a segment of devices does: the
/// bare [`esc::Segment`] or the whole simulated arm ([`YoubotArm`]). The bus's
/// in-process wire and `serve` work with either.
pub trait Emulated: Send {
    /// Processes one frame in place; see [`esc::Segment::process_frame`].
    fn process_frame(&mut self, frame: &mut [u8]) -> Result<esc::Reply, esc::FrameError>;
    /// Moves virtual time by `dt` (a served segment follows the wall clock this way).
    ///
    /// # Errors
    /// [`SimError`] if the emulation cannot go on (the plant's state went
    /// non-finite).
    fn advance(&mut self, dt: std::time::Duration) -> Result<(), SimError>;
}

impl Emulated for esc::Segment {
    fn process_frame(&mut self, frame: &mut [u8]) -> Result<esc::Reply, esc::FrameError> {
        esc::Segment::process_frame(self, frame)
    }

    fn advance(&mut self, dt: std::time::Duration) -> Result<(), SimError> {
        esc::Segment::advance(self, dt);
        Ok(())
    }
}

impl Emulated for YoubotArm {
    fn process_frame(&mut self, frame: &mut [u8]) -> Result<esc::Reply, esc::FrameError> {
        YoubotArm::process_frame(self, frame)
    }

    fn advance(&mut self, dt: std::time::Duration) -> Result<(), SimError> {
        YoubotArm::advance(self, dt)
    }
}

pub use arm_fault::{ArmFault, UnknownFault};
pub use joint::{
    CommandLimits, CommandRecord, JointConfig, JointFault, JointModule, JointPort, MechanicalState,
    SingleInertia,
};
pub use plant::{Friction, Plant, PlantConfig, PlantError, PlantPort, SharedPlant};
pub use youbot_segment::{ArmConfig, SimError, YoubotArm};
