//! [`Workspace`]: every buffer the runtime engine's recursions write, allocated once
//! for one model, so that a call allocates nothing.
//!
//! The engine ([`TypedEngine`](super::TypedEngine)) is the model compiled once and
//! never written; the workspace is the scratch of its calls, written by every call
//! and read back through the result the call returns (a slice of `τ`, `g`, `C·q̇` or
//! `q̈`, the mass matrix, a Jacobian). It holds no number of the model, and every call
//! writes each buffer it reads before reading it. One engine can serve several
//! workspaces (one per thread), and a workspace serves its engine, a clone of it, or
//! an engine of the same model loaded again. Handed to an engine of a model with other
//! links, joints or frames (the [`DynamicsView::is_view_of`] fingerprint) or another
//! size, a call is refused with [`StateError::ForeignWorkspace`] before anything is
//! computed.
//!
//! [`DynamicsView::is_view_of`]: crate::model::DynamicsView::is_view_of

use nalgebra::DMatrix;

use super::batch::BodyLanes;
use super::compiled::CompiledTree;
use super::error::StateError;
use super::joints::{LinkAcceleration, LinkTwist, at_rest};
use crate::model::roles::{LinkInertia, ParentLink, ThisLink};
use crate::semantics::{AtRest, PartialWrench, Pose, PoseCoords, Wrench};

/// The preallocated buffers of one model's calls: see the [module docs](self). Made by
/// [`TypedEngine::workspace`](super::TypedEngine::workspace).
///
/// ```
/// use semdyn::dynamics::{JointSlice, TypedEngine};
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store_gripper.urdf");
/// let model = semdyn::formats::read(std::path::Path::new(path), None)?;
/// let engine = TypedEngine::new(&model);
/// let mut ws = engine.workspace();
/// let q = JointSlice::positions(&[0.1, 0.6, -0.9, 0.5, 1.0]);
/// let (still, rest) = (JointSlice::velocities(&[0.0; 5]), JointSlice::accelerations(&[0.0; 5]));
/// // Each call writes into the workspace and returns a view of its result.
/// let g = engine.gravity_in(&mut ws, q)?.to_vec();
/// let tau = engine.inverse_dynamics_in(&mut ws, q, still, rest)?;
/// assert_eq!(*tau, *g);
/// // A workspace of another model is refused, not misread.
/// let other = TypedEngine::new(&semdyn::formats::read(
///     std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/models/panda7.urdf")),
///     None,
/// )?);
/// assert!(other.gravity_in(&mut ws, JointSlice::positions(&[0.0; 7])).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Workspace {
    /// The fingerprint of the model the workspace was made for.
    fingerprint: u64,
    /// Every body's pose in its parent (the root's the identity).
    pub(crate) x_cp: Vec<Pose<ThisLink, ParentLink>>,
    /// Every body's twist relative to the world.
    pub(crate) v: Vec<LinkTwist<ThisLink>>,
    /// Every body's spatial acceleration relative to the world.
    pub(crate) a: Vec<LinkAcceleration<ThisLink>>,
    /// Every body's acceleration at rest (`g(q)`).
    pub(crate) rest: Vec<AtRest<LinkAcceleration<ThisLink>>>,
    /// Every wrench on a body but its parent's, summed as the backward pass goes.
    pub(crate) others: Vec<PartialWrench<ThisLink, ThisLink, ThisLink>>,
    /// Every body's composite inertia (the CRBA).
    pub(crate) composite: Vec<LinkInertia>,
    /// Every body's pose relative to the world (the Jacobians).
    pub(crate) world: Vec<crate::semantics::Pose<ThisLink, crate::semantics::World>>,
    /// The joint-space result of the last call: `τ`, `g`, `C·q̇` or `q̈`, one per
    /// movable joint.
    pub(crate) out: Vec<f64>,
    /// The mass matrix over the movable joints (forward dynamics leaves its factor
    /// here when no joint is a mimic).
    pub(crate) m: DMatrix<f64>,
    /// The last Jacobian, `6 × dof`.
    pub(crate) jacobian: DMatrix<f64>,
    /// The degrees of freedom of the model (the coordinates of `q`).
    dof: usize,
    /// The batch RNEA's values of one group of states, per joint (empty for a model
    /// with mimic joints, whose batch takes the single-state path).
    pub(crate) batch: Vec<BodyLanes>,
    /// For a model with mimic joints, the coupled calls' buffers (empty otherwise):
    /// the loops above run on every movable joint, and these hold the joints' values
    /// and the results on the coordinates.
    pub(crate) coupled: Coupled,
}

/// The buffers of a call on a model with mimic joints: the movable joints' `q`, `q̇`,
/// `q̈` from the coordinates', and the results gathered back onto the coordinates.
#[derive(Clone, Debug, Default)]
pub(crate) struct Coupled {
    /// The joints' positions.
    pub(crate) q: Vec<f64>,
    /// The joints' rates.
    pub(crate) qd: Vec<f64>,
    /// The joints' accelerations.
    pub(crate) qdd: Vec<f64>,
    /// The coordinates' `τ`, `g`, `C·q̇` or `q̈`.
    pub(crate) out: Vec<f64>,
    /// The coordinates' mass matrix `Gᵀ·M·G`.
    pub(crate) m: DMatrix<f64>,
    /// The coordinates' Jacobian `J·G`.
    pub(crate) jacobian: DMatrix<f64>,
}

impl Workspace {
    /// The buffers for the compiled model `tree`, whose fingerprint is `fingerprint`.
    pub(crate) fn new(fingerprint: u64, tree: &CompiledTree) -> Workspace {
        let bodies = tree.bodies();
        let joints = tree.joint_count();
        let dof = tree.dof();
        let coupled = match tree.coupling {
            None => Coupled::default(),
            Some(_) => Coupled {
                q: vec![0.0; joints],
                qd: vec![0.0; joints],
                qdd: vec![0.0; joints],
                out: vec![0.0; dof],
                m: DMatrix::zeros(dof, dof),
                jacobian: DMatrix::zeros(6, dof),
            },
        };
        let (v0, a0) = at_rest::<ThisLink>();
        Workspace {
            fingerprint,
            x_cp: vec![Pose::assume_from_raw(PoseCoords::identity()); bodies],
            v: vec![v0; bodies],
            a: vec![a0; bodies],
            rest: vec![AtRest::derived(a0); bodies],
            others: vec![Wrench::zero(); bodies],
            // Every entry overwritten by each CRBA before it is read.
            composite: tree.inertia.clone(),
            world: vec![Pose::assume_from_raw(PoseCoords::identity()); bodies],
            out: vec![0.0; joints],
            m: DMatrix::zeros(joints, joints),
            jacobian: DMatrix::zeros(6, joints),
            dof,
            batch: match tree.coupling {
                None => vec![BodyLanes::ZERO; joints],
                Some(_) => Vec::new(),
            },
            coupled,
        }
    }

    /// The degrees of freedom of the model it was made for.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Refuses a workspace made for another model than the one of `fingerprint` with
    /// `dof` degrees of freedom.
    #[inline]
    pub(crate) fn check(&self, fingerprint: u64, dof: usize) -> Result<(), StateError> {
        if self.fingerprint != fingerprint || self.dof() != dof {
            return Err(StateError::ForeignWorkspace {
                workspace: self.dof(),
                engine: dof,
            });
        }
        Ok(())
    }
}
