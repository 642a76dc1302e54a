//! [`Coupled`]: any engine of a model's movable joints, taken to the model's
//! coordinates through the coupling of its mimic joints.
//!
//! The convention engines read their model through a file format (a KDL chain, a
//! Featherstone model) that has no mimic joint, as KDL and RBDA's `model` structure
//! have none. Their users couple joints outside the engine, and so does this: the
//! engine is built on the model with every mimic joint free
//! ([`Model::without_mimics`]), and [`Coupled`] feeds it the joints' values `G·q + b`
//! and takes its results back with `Gᵀ` (torques), `Gᵀ·M·G` (the mass matrix) and the
//! coupled equations of motion `Gᵀ·M·G · q̈ = τ − Gᵀ·(C·q̇ + g)` (forward dynamics,
//! Featherstone, *Rigid Body Dynamics Algorithms*, §3.2). The runtime engine
//! ([`TypedEngine`](super::TypedEngine)) does the same inside its workspace.

use nalgebra::{DMatrix, DVector};

use super::engine::{DynamicsEngine, ExternalWrench, check_state};
use super::error::{StateError, WrenchError};
use super::joint_space::{
    AsModeled, JointAcceleration, JointPosition, JointSlice, JointTorque, JointVelocity,
};
use crate::model::{Coupling, Model};

/// An engine of the movable joints, on the coordinates: see the [module docs](self).
///
/// ```
/// use semdyn::conventions::featherstone::FeatherstoneEngine;
/// use semdyn::dynamics::{Coupled, DynamicsEngine, JointSlice, TypedEngine};
/// let model = semdyn::formats::urdf::read(r#"<robot name="g">
///   <link name="palm"/>
///   <link name="left"><inertial><mass value="0.1"/><origin xyz="0 0.02 0"/>
///     <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
///   <link name="right"><inertial><mass value="0.1"/><origin xyz="0 -0.02 0"/>
///     <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
///   <joint name="l" type="revolute"><parent link="palm"/><child link="left"/>
///     <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
///   <joint name="r" type="revolute"><parent link="palm"/><child link="right"/>
///     <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/>
///     <mimic joint="l" multiplier="-1"/></joint></robot>"#)?;
/// let featherstone = Coupled::new(&model, FeatherstoneEngine::new)?;
/// let typed = TypedEngine::new(&model);
/// assert_eq!(featherstone.dof(), 1);
/// let q = JointSlice::positions(&[0.4]);
/// let (a, b) = (featherstone.gravity(q)?, typed.gravity(q)?);
/// assert!((a[0] - b[0]).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Coupled<E> {
    engine: E,
    coupling: Coupling,
}

impl<E: DynamicsEngine> Coupled<E> {
    /// The engine `build` makes of `model` with its mimic joints free, coupled by
    /// `model`'s mimics; the engine's joints are the model's movable joints in tree
    /// order (what every engine of this crate keeps).
    pub fn new<Err>(
        model: &Model,
        build: impl FnOnce(&Model) -> Result<E, Err>,
    ) -> Result<Coupled<E>, Err> {
        let coupling = Coupling::new(model);
        // A `<mimic>` on a fixed joint couples nothing, but a format without mimics
        // still cannot say it.
        let engine = if model.joints().iter().all(|j| j.mimic.is_none()) {
            build(model)?
        } else {
            build(&model.without_mimics())?
        };
        Ok(Coupled { engine, coupling })
    }

    /// The engine of the movable joints.
    pub fn engine(&self) -> &E {
        &self.engine
    }

    /// The coupling.
    pub fn coupling(&self) -> &Coupling {
        &self.coupling
    }

    /// The joints' positions, rates and accelerations at the coordinates'.
    fn joints(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> [Vec<f64>; 3] {
        let c = &self.coupling;
        [c.positions(q), c.rates(qd), c.rates(qdd)]
    }
}

impl<E: DynamicsEngine> DynamicsEngine for Coupled<E> {
    fn name(&self) -> &'static str {
        self.engine.name()
    }

    fn dof(&self) -> usize {
        self.coupling.dof()
    }

    fn inverse_dynamics(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        qdd: JointSlice<'_, AsModeled, JointAcceleration>,
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q.as_slice(), qd.as_slice(), qdd.as_slice()])?;
        let [q, qd, qdd] = self.joints(&q, &qd, &qdd);
        let tau = self.engine.inverse_dynamics(
            JointSlice::positions(&q),
            JointSlice::velocities(&qd),
            JointSlice::accelerations(&qdd),
        )?;
        Ok(self.coupling.reduce(tau.as_slice()))
    }

    fn inverse_dynamics_with_wrenches(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        qdd: JointSlice<'_, AsModeled, JointAcceleration>,
        external: &[ExternalWrench],
    ) -> Result<DVector<f64>, WrenchError> {
        check_state(self.dof(), &[q.as_slice(), qd.as_slice(), qdd.as_slice()])?;
        let [q, qd, qdd] = self.joints(&q, &qd, &qdd);
        let tau = self.engine.inverse_dynamics_with_wrenches(
            JointSlice::positions(&q),
            JointSlice::velocities(&qd),
            JointSlice::accelerations(&qdd),
            external,
        )?;
        Ok(self.coupling.reduce(tau.as_slice()))
    }

    fn gravity(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q.as_slice()])?;
        let q = self.coupling.positions(&q);
        let g = self.engine.gravity(JointSlice::positions(&q))?;
        Ok(self.coupling.reduce(g.as_slice()))
    }

    fn coriolis(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q.as_slice(), qd.as_slice()])?;
        let (q, qd) = (self.coupling.positions(&q), self.coupling.rates(&qd));
        let c = self
            .engine
            .coriolis(JointSlice::positions(&q), JointSlice::velocities(&qd))?;
        Ok(self.coupling.reduce(c.as_slice()))
    }

    fn mass_matrix(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
    ) -> Result<DMatrix<f64>, StateError> {
        check_state(self.dof(), &[q.as_slice()])?;
        let q = self.coupling.positions(&q);
        let m = self.engine.mass_matrix(JointSlice::positions(&q))?;
        Ok(self.coupling.reduce_matrix(&m))
    }

    /// The coupled equations of motion solved through `Gᵀ·M·G` (a dense `LᵀL`
    /// factor); the engine's own forward dynamics has no coordinate for a follower.
    fn forward_dynamics(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        tau: JointSlice<'_, AsModeled, JointTorque>,
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q.as_slice(), qd.as_slice(), tau.as_slice()])?;
        if self.coupling.is_identity() {
            return self.engine.forward_dynamics(q, qd, tau);
        }
        let n = self.dof();
        let rest = vec![0.0; n];
        let bias = self.inverse_dynamics(q, qd, JointSlice::accelerations(&rest))?;
        let mut m = self.mass_matrix(q)?;
        let mut qdd = DVector::from_column_slice(&tau) - bias;
        // The coupling fills in the tree's sparsity: the dense factor names the
        // coordinate where M is not positive definite.
        let descending: Vec<usize> = (0..n).rev().collect();
        let dense = |k: usize| super::ltl::chain_ancestors(&descending, k);
        super::ltl::factor_and_solve(&mut m, qdd.as_mut_slice(), n, dense)?;
        Ok(qdd)
    }
}
