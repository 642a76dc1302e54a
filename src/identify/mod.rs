//! Inertial-parameter identification from a recorded run: the run as read
//! ([`record`]: angles, currents and the motor torque they mean), and the signals a
//! regressor needs from it ([`signal`]: zero-phase filtering and differentiation of
//! the angles); the parameters a regressor can tell apart ([`base`]).

pub mod base;
pub mod record;
pub mod signal;
