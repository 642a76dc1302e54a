//! The arm's gravity torques in the raw (driver) convention: the raw angles taken to
//! the model's store angles through the candle offsets, `g(q)` from an engine on the
//! store model, the torques taken back to raw directions. What a gravity-compensating
//! controller commands and what the simulated plant's motors must supply to hold.

use crate::dynamics::{DynamicsEngine, StateError};

use super::angles::{AngleError, CandleOffsets, JointTorques, RawAngles, Store};
use super::joints::JOINT_COUNT;

/// Why the gravity torques could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GravityError {
    /// A joint angle (or a torque) is not finite.
    #[error(transparent)]
    Angle(#[from] AngleError),
    /// The engine refused the state.
    #[error("the dynamics refused the state: {0}")]
    State(#[from] StateError),
    /// The engine is not a 5-joint arm.
    #[error("the model has {dof} degrees of freedom, the arm 5")]
    Dof {
        /// The engine's degrees of freedom.
        dof: usize,
    },
}

/// `g(q)` \[N·m, raw direction\] at raw angles `q` \[rad\], with `engine` on a model
/// in store angles and `offsets` relating the two conventions.
///
/// # Errors
/// [`GravityError`] for a non-finite angle, a refused state or a model of another
/// size.
pub fn raw_gravity<E: DynamicsEngine + ?Sized>(
    engine: &E,
    offsets: &CandleOffsets,
    q: [f64; JOINT_COUNT],
) -> Result<[f64; JOINT_COUNT], GravityError> {
    if engine.dof() != JOINT_COUNT {
        return Err(GravityError::Dof { dof: engine.dof() });
    }
    let q_store = RawAngles::try_new(q)?.to_store(offsets);
    let g = engine.gravity(q_store.as_array())?;
    let g: [f64; JOINT_COUNT] = core::array::from_fn(|j| g[j]);
    Ok(*JointTorques::<Store>::try_new(g)?.to_raw().as_array())
}
