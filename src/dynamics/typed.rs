//! [`TypedEngine`]: the typed recursions ([`rnea`](super::rnea), [`crba`](super::crba),
//! [`aba`](super::aba)) on a model loaded at runtime, behind the
//! [`DynamicsEngine`] interface.

use nalgebra::{DMatrix, DVector, Vector3};

use super::engine::{
    DynamicsEngine, ExternalWrench, StateError, WrenchError, check_state, check_wrenches,
};
use super::rnea::Environment;
use super::rnea::{ExternalOnBody, inverse_dynamics};
use crate::model::roles::{SourceLink, ThisLink};
use crate::model::{DynamicsView, Model};
use crate::semantics::{ForceCoords, Wrench};

/// The typed engine for one model: fixed joints merged ([`DynamicsView`]), one body
/// per degree of freedom.
#[derive(Clone, Debug)]
pub struct TypedEngine {
    view: DynamicsView,
    /// Link names by link id, to place external wrenches.
    links: Vec<String>,
}

impl TypedEngine {
    /// The engine for `model`.
    ///
    /// ```
    /// use semdyn::dynamics::{DynamicsEngine, TypedEngine};
    /// let model = semdyn::formats::urdf::read(r#"<robot name="p">
    ///   <link name="base"/>
    ///   <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    ///     <axis xyz="0 1 0"/></joint></robot>"#)?;
    /// let engine = TypedEngine::new(&model);
    /// // The holding torque of 2 kg at 0.5 m: −m·g·c = −9.81 N·m.
    /// assert!((engine.gravity(&[0.0])?[0] + 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(model: &Model) -> TypedEngine {
        TypedEngine {
            view: DynamicsView::new(model),
            links: model.links().iter().map(|l| l.name.clone()).collect(),
        }
    }

    /// The dynamics view the engine runs on.
    pub fn view(&self) -> &DynamicsView {
        &self.view
    }

    /// Each external wrench, from its link's origin and axes to the origin and axes of
    /// the body the link was merged into (T5/F3 through the placement).
    fn external_on_bodies(
        &self,
        external: &[ExternalWrench],
    ) -> Result<Vec<(usize, ExternalOnBody)>, WrenchError> {
        check_wrenches(external)?;
        external
            .iter()
            .map(|w| {
                let link = self
                    .links
                    .iter()
                    .position(|n| *n == w.link)
                    .ok_or_else(|| WrenchError::UnknownLink(w.link.clone()))?;
                let placement = self.view.placement(link);
                // The user's numbers, named: on the body the link is part of, at the
                // link origin, in the link axes.
                let at_link: Wrench<SourceLink, ThisLink, Environment, SourceLink> =
                    Wrench::assume_from_raw(ForceCoords {
                        moment: w.moment,
                        force: w.force,
                    });
                Ok((placement.body, at_link.transform_by(&placement.pose)))
            })
            .collect()
    }
}

impl DynamicsEngine for TypedEngine {
    fn name(&self) -> &'static str {
        "typed"
    }

    fn dof(&self) -> usize {
        self.view.dof()
    }

    fn inverse_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd, qdd])?;
        Ok(inverse_dynamics(
            &self.view,
            q,
            qd,
            qdd,
            &self.view.gravity,
            &[],
        ))
    }

    fn inverse_dynamics_with_wrenches(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        external: &[ExternalWrench],
    ) -> Result<DVector<f64>, WrenchError> {
        check_state(self.dof(), &[q, qd, qdd])?;
        let on_bodies = self.external_on_bodies(external)?;
        Ok(inverse_dynamics(
            &self.view,
            q,
            qd,
            qdd,
            &self.view.gravity,
            &on_bodies,
        ))
    }

    fn gravity(&self, q: &[f64]) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q])?;
        let zero = vec![0.0; self.dof()];
        Ok(inverse_dynamics(
            &self.view,
            q,
            &zero,
            &zero,
            &self.view.gravity,
            &[],
        ))
    }

    fn coriolis(&self, q: &[f64], qd: &[f64]) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd])?;
        let zero = vec![0.0; self.dof()];
        Ok(inverse_dynamics(
            &self.view,
            q,
            qd,
            &zero,
            &Vector3::zeros(),
            &[],
        ))
    }

    /// The composite-rigid-body algorithm ([`crba`](super::crba)).
    fn mass_matrix(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        check_state(self.dof(), &[q])?;
        Ok(super::crba::mass_matrix(&self.view, q))
    }

    /// The articulated-body algorithm ([`aba`](super::aba)); a moving subtree without
    /// mass gives `StateError::NotPositiveDefinite` naming the first joint whose `q̈`
    /// is not a number.
    fn forward_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd, tau])?;
        let qdd = super::aba::forward_dynamics(&self.view, q, qd, tau);
        match qdd.iter().position(|x| !x.is_finite()) {
            None => Ok(qdd),
            Some(joint) => Err(StateError::NotPositiveDefinite { joint }),
        }
    }
}
