//! Inertial-parameter identification from a recorded run: the run as read
//! ([`record`]: angles, currents and the motor torque they mean), the signals a
//! regressor needs from it ([`signal`]: zero-phase filtering and differentiation;
//! [`samples`]: the filtered samples in the model's convention), the stacked
//! regressor with friction and armature columns ([`stack`]), the parameters it can
//! tell apart ([`base`]), the estimators ([`estimate`]), physical consistency
//! ([`physical`]), a fit scored on other data ([`validate`]) and written back into
//! the model ([`update`]); the whole run and its report ([`identification`]).

pub mod base;
pub mod estimate;
pub mod identification;
pub mod physical;
pub mod record;
pub mod samples;
pub mod signal;
pub mod stack;
pub mod update;
pub mod validate;
