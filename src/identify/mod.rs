//! Inertial-parameter identification from a recorded run: the signals a regressor
//! needs from what the arm measured ([`signal`]: zero-phase filtering and
//! differentiation of the angles).

pub mod signal;
