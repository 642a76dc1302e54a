//! Control of the arm: [`safety`], the only path from a controller to the bus, and
//! the controllers behind it ([`gravcomp`], [`tracking`] with its [`cascade`],
//! [`velocity`] estimates and [`friction`] compensation); the desired motions they
//! track ([`trajectory`], the [`excitation`] for identification); what stops them
//! ([`error`]).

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
