//! Rigid-body dynamics on the canonical model, written with the typed relations.

pub mod engine;

pub use engine::{DynamicsEngine, StateError, check_state};
pub mod rnea;

pub use rnea::{TypedEngine, gravity_as_base_acceleration};
pub mod check;
