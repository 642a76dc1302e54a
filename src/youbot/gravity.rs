//! The arm's gravity torques in the raw (driver) convention: the raw angles taken to
//! the model's convention `C` through the candle offsets (store angles for the store
//! model; raw for youbot_description, whose `q` is the driver's), `g(q)` from an
//! engine on the model, the torques taken back to raw directions. What a gravity-compensating
//! controller commands and what the simulated plant's motors must supply to hold.

use crate::dynamics::{DynamicsEngine, StateError, TypedEngine, Workspace};

use super::angles::{
    AngleError, CandleOffsets, Convention, JointAccelerations, JointTorques, JointVelocities, Raw,
    RawAngles,
};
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

/// `g(q)` \[N·m, raw direction\] at raw angles `q`, with `engine` on a model whose
/// joint angles are in convention `C` (e.g. [`Store`](super::angles::Store)), `offsets`
/// relating `C` to raw, written through `ws` (allocation-free).
///
/// # Errors
/// [`GravityError`] for a refused state, a workspace of another model or a model of
/// another size.
pub fn raw_gravity<C: Convention>(
    engine: &TypedEngine,
    ws: &mut Workspace,
    offsets: &CandleOffsets,
    q: &RawAngles,
) -> Result<JointTorques<Raw>, GravityError> {
    if engine.dof() != JOINT_COUNT {
        return Err(GravityError::Dof { dof: engine.dof() });
    }
    let q_model = q.convert::<C>(offsets);
    let g = engine.gravity_in(ws, q_model.as_slice())?;
    Ok(JointTorques::<C>::try_from_slice(g)?.to_raw())
}

/// Inverse dynamics `τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q)` \[N·m, raw direction\] at the raw
/// state `(q, q̇, q̈)`, with `engine` on a model in convention `C`: the state taken to
/// `C` (angles through `offsets`, rates and accelerations through the direction
/// signs), the torques back to raw. Written through `ws` (allocation-free).
///
/// ```
/// use semdyn::youbot::gravity::{raw_gravity, raw_inverse_dynamics};
/// use semdyn::youbot::{JointAccelerations, JointVelocities, RawAngles, Raw, Store};
/// use semdyn::youbot::angles::CandleOffsets;
/// let model = semdyn::youbot::reference::store_model()?;
/// let engine = semdyn::dynamics::TypedEngine::new(&model);
/// let mut ws = engine.workspace();
/// let offsets = CandleOffsets::quick_reference();
/// let q = RawAngles::candle(&offsets);
/// let rest = JointVelocities::<Raw>::zero();
/// let tau = raw_inverse_dynamics::<Store>(&engine, &mut ws, &offsets, &q, &rest, &JointAccelerations::zero())?;
/// let g = raw_gravity::<Store>(&engine, &mut ws, &offsets, &q)?;
/// assert_eq!(tau, g); // at rest, inverse dynamics is gravity
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`GravityError`] for a refused state, a workspace of another model or a model of
/// another size.
pub fn raw_inverse_dynamics<C: Convention>(
    engine: &TypedEngine,
    ws: &mut Workspace,
    offsets: &CandleOffsets,
    q: &RawAngles,
    qd: &JointVelocities<Raw>,
    qdd: &JointAccelerations<Raw>,
) -> Result<JointTorques<Raw>, GravityError> {
    if engine.dof() != JOINT_COUNT {
        return Err(GravityError::Dof { dof: engine.dof() });
    }
    let (q, qd, qdd) = (
        q.convert::<C>(offsets),
        qd.convert::<C>(),
        qdd.convert::<C>(),
    );
    let tau = engine.inverse_dynamics_in(ws, q.as_slice(), qd.as_slice(), qdd.as_slice())?;
    Ok(JointTorques::<C>::try_from_slice(tau)?.to_raw())
}
