//! The interface every dynamics engine offers: the typed engine of this module and
//! the convention engines of [`conventions`](crate::conventions), so that they can
//! be cross-checked state by state.
//!
//! Conventions shared by all engines: `q`, `q̇`, `q̈` and `τ` are in the order of
//! [`Model::movable_joints`](crate::model::Model::movable_joints) (the body order of
//! [`DynamicsView`](crate::model::DynamicsView)); revolute values in rad, rad/s,
//! rad/s², N·m; prismatic in m, m/s, m/s², N; gravity is the model's
//! [`gravity`](crate::model::Model::gravity), in the root frame; the root is fixed.

use nalgebra::{DMatrix, DVector};

pub use crate::model::statics::StateError;

/// A rigid-body dynamics engine for one model.
pub trait DynamicsEngine {
    /// A short name for reports ("typed", "kdl", "featherstone").
    fn name(&self) -> &'static str;

    /// Degrees of freedom.
    fn dof(&self) -> usize;

    /// Inverse dynamics: the joint torques `τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q)` that
    /// produce `q̈` at `(q, q̇)` (no external wrenches).
    fn inverse_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<DVector<f64>, StateError>;

    /// The gravity torques `g(q)`: what holds the model still.
    fn gravity(&self, q: &[f64]) -> Result<DVector<f64>, StateError>;

    /// The Coriolis and centrifugal torques `C(q, q̇)·q̇`.
    fn coriolis(&self, q: &[f64], qd: &[f64]) -> Result<DVector<f64>, StateError>;

    /// The joint-space mass matrix `M(q)` (symmetric, full).
    fn mass_matrix(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError>;

    /// Forward dynamics: `q̈` for torques `τ` at `(q, q̇)`.
    fn forward_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, StateError>;
}

/// Checks that each of `vectors` has `dof` finite entries.
pub fn check_state(dof: usize, vectors: &[&[f64]]) -> Result<(), StateError> {
    for v in vectors {
        if v.len() != dof {
            return Err(StateError::Length {
                expected: dof,
                got: v.len(),
            });
        }
        if let Some(index) = v.iter().position(|x| !x.is_finite()) {
            return Err(StateError::NonFinite {
                index,
                value: v[index],
            });
        }
    }
    Ok(())
}
