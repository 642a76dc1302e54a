//! Simulation of the hardware semdyn drives, for tests and CI without a robot.
//!
//! - [`esc`]: the EtherCAT slave controller emulator (frames in, frames out) and the
//!   emulated youBot arm segment.

pub mod esc;
