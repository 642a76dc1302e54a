//! Rigid-body dynamics on the canonical model, written with the typed relations.
//!
//! # Module map
//!
//! - [`error`]: what the dynamics refuse ([`StateError`], [`WrenchError`],
//!   [`KinematicsError`], [`ChainError`], [`BatchError`], [`TagCheckError`]).
//! - [`engine`]: the [`DynamicsEngine`] interface every engine offers (typed and
//!   convention engines), and the state check they share.
//! - [`coupled`]: [`Coupled`], an engine of the movable joints taken to the
//!   coordinates through the mimic joints' coupling.
//! - [`joint_space`]: joint values tagged with their convention and quantity
//!   ([`JointSlice`]), what the runtime engine's calls take.
//! - [`rnea`]: recursive Newton-Euler, per-joint steps generic over role markers.
//! - [`typed`]: [`TypedEngine`], the runtime engine: a model (chain or tree) compiled
//!   once, its calls writing into a [`Workspace`] ([`workspace`]) without allocating;
//!   the [`DynamicsEngine`] interface on top.
//! - [`fixed`]: [`FixedChain<N>`](fixed::FixedChain), the same steps for a serial
//!   chain of `N` joints known at compile time: arrays, no allocation.
//! - [`crba`]: the mass matrix; forward dynamics is `M`, the RNEA's bias and `M`'s
//!   factor of the tree's sparsity (crate-internal `ltl`).
//! - [`aba`]: the articulated-body algorithm, an independent forward dynamics for the
//!   cross-checks.
//! - `batch`: the RNEA over a batch of states, four at a time in SIMD lanes (the
//!   crate-internal `lane` values), behind both engines' `inverse_dynamics_batch`.
//! - [`kinematics`]: forward kinematics and Jacobians.
//! - [`regressor`]: the inertial-parameter regressor.
//! - [`check`]: seeded states, the cross-check of the engines, the identities.
//!
//! The typed chain of one robot, with a marker per link, is in
//! [`youbot::chain`](crate::youbot::chain).

pub mod aba;
pub(crate) mod batch;
pub mod check;
pub(crate) mod compiled;
pub mod coupled;
pub mod crba;
pub mod engine;
pub mod error;
pub mod fixed;
pub mod joint_space;
pub(crate) mod joints;
pub mod kinematics;
pub(crate) mod lane;
pub(crate) mod ltl;
pub mod regressor;
pub mod rnea;
pub mod typed;
pub mod workspace;

pub use coupled::Coupled;
pub use engine::{DynamicsEngine, ExternalWrench, check_state, check_wrenches};
pub use error::{
    BatchError, ChainError, KinematicsError, StateError, TagCheckError, WrenchComponent,
    WrenchError,
};
pub use fixed::FixedChain;
pub use joint_space::{AsModeled, JointConvention, JointSlice};
pub use rnea::gravity_as_base_acceleration;
pub use typed::TypedEngine;
pub use workspace::Workspace;
