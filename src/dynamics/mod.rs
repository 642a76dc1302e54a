//! Rigid-body dynamics on the canonical model, written with the typed relations.

pub mod aba;
pub mod check;
pub mod crba;
pub mod engine;
pub(crate) mod joints;
pub mod kinematics;
pub mod regressor;
pub mod rnea;

pub use engine::{
    DynamicsEngine, ExternalWrench, StateError, WrenchError, check_state, check_wrenches,
};
pub use rnea::{TypedEngine, gravity_as_base_acceleration};
