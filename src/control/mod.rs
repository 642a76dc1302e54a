//! Control of the arm: [`safety`], the only path from a controller to the bus, and
//! the controllers behind it ([`gravcomp`]); the desired motions they track
//! ([`trajectory`]); what stops them ([`error`]).

pub mod cascade;
pub mod error;
pub mod excitation;
pub mod friction;
pub mod gravcomp;
pub mod safety;
pub mod tracking;
pub mod trajectory;
pub mod velocity;

pub use error::{GainsError, LimitsError, RunFault, Trip};
