//! The interface every dynamics engine offers: the typed engine of this module and
//! the convention engines of [`conventions`](crate::conventions), so that they can
//! be cross-checked state by state.
//!
//! Conventions shared by all engines: `q`, `q̇`, `q̈` and `τ` are in the order of
//! [`Model::movable_joints`](crate::model::Model::movable_joints) (the body order of
//! [`DynamicsView`](crate::model::DynamicsView)); revolute values in rad, rad/s,
//! rad/s², N·m; prismatic in m, m/s, m/s², N; gravity is the model's
//! [`gravity`](crate::model::Model::gravity), in the root frame; the root is fixed.

use nalgebra::{DMatrix, DVector, Vector3};

pub use crate::model::statics::StateError;

/// A wrench the environment exerts on one link (a contact, a payload, a push): the
/// force and the moment about the link's origin, both in the link's axes (the URDF
/// link frame), N and N·m.
///
/// This is the convention of KDL's `f_ext` (per segment, in its tip frame) and of
/// Pinocchio's `fext` (per joint, in the joint's local frame), sign included: the
/// wrench acts **on** the link, so holding still against it takes
/// `τ = g(q) − Jᵀ·w`. Each engine resolves the link in its own structure (a body
/// after fixed joints are merged, a KDL segment, a Featherstone body in base
/// coordinates), which is what makes their agreement a check.
#[derive(Clone, Debug, PartialEq)]
pub struct ExternalWrench {
    /// The link acted on, by name.
    pub link: String,
    /// The force, in the link's axes (N).
    pub force: Vector3<f64>,
    /// The moment about the link's origin, in the link's axes (N·m).
    pub moment: Vector3<f64>,
}

impl ExternalWrench {
    /// The wrench `force`, `moment` on `link`.
    pub fn new(link: impl Into<String>, force: [f64; 3], moment: [f64; 3]) -> ExternalWrench {
        ExternalWrench {
            link: link.into(),
            force: Vector3::from(force),
            moment: Vector3::from(moment),
        }
    }
}

/// Why inverse dynamics with external wrenches was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WrenchError {
    /// The joint state is not valid for the model.
    #[error(transparent)]
    State(#[from] StateError),
    /// No link of the model has this name.
    #[error("external wrench on `{0}`: no link of that name in the model")]
    UnknownLink(String),
    /// A force or moment component is NaN or infinite.
    #[error("external wrench on `{link}`: {what} is {value:?}, not finite")]
    NonFinite {
        /// The link named by the wrench.
        link: String,
        /// Which component (`force[1]`, `moment[2]`, ...).
        what: String,
        /// The component's vector.
        value: [f64; 3],
    },
}

/// Checks that every component of every wrench is finite.
pub fn check_wrenches(external: &[ExternalWrench]) -> Result<(), WrenchError> {
    for w in external {
        for (what, v) in [("force", &w.force), ("moment", &w.moment)] {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(WrenchError::NonFinite {
                    link: w.link.clone(),
                    what: format!("{what}[{k}]"),
                    value: [v.x, v.y, v.z],
                });
            }
        }
    }
    Ok(())
}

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

    /// Inverse dynamics with wrenches the environment exerts on links
    /// ([`ExternalWrench`]): `τ = M·q̈ + C·q̇ + g − Σ Jᵢᵀ·wᵢ`. Several wrenches may act on
    /// one link; a wrench on the fixed root changes no torque.
    fn inverse_dynamics_with_wrenches(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        external: &[ExternalWrench],
    ) -> Result<DVector<f64>, WrenchError>;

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
