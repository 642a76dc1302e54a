//! Forward kinematics of the dynamics view and the static gravity torques `g(q)`,
//! computed from subtree centres of mass: no recursion over velocities, so it is an
//! independent check of the dynamics engines and what the lint uses for its
//! per-consumer numbers.

use nalgebra::{DVector, Vector3};

use super::dynamics_view::DynamicsView;
use super::joint::LinkId;
use crate::semantics::PoseCoords;

/// Why a joint-space vector was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StateError {
    /// The vector has the wrong length.
    #[error("expected {expected} joint values, got {got}")]
    Length {
        /// Degrees of freedom.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("joint value {index} is {value}, not a finite number")]
    NonFinite {
        /// Index in `q`.
        index: usize,
        /// The value.
        value: f64,
    },
    /// Forward dynamics has no `q̈`: the mass matrix is not positive definite (a moving
    /// subtree without mass), first seen at this joint.
    #[error(
        "the mass matrix is not positive definite at joint value {joint} (does a moving subtree have no mass?): q̈ is not defined"
    )]
    NotPositiveDefinite {
        /// Index in `q` of the first joint without a defined acceleration.
        joint: usize,
    },
    /// The workspace handed to a runtime engine's call was made for another model (a
    /// [`Workspace`](crate::dynamics::Workspace) is sized and marked for one).
    #[error(
        "the workspace was made for another model ({workspace} degrees of freedom) than this engine's ({engine}): make one with this engine's workspace()"
    )]
    ForeignWorkspace {
        /// The degrees of freedom of the workspace's model.
        workspace: usize,
        /// The engine's degrees of freedom.
        engine: usize,
    },
}

fn check(view: &DynamicsView, q: &[f64]) -> Result<(), StateError> {
    if q.len() != view.dof() {
        return Err(StateError::Length {
            expected: view.dof(),
            got: q.len(),
        });
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(StateError::NonFinite {
            index,
            value: q[index],
        }),
        None => Ok(()),
    }
}

/// The pose of every body frame in the root frame at `q` (the coordinates; a mimic
/// joint's body at its leader's value through the view's coupling).
pub fn body_poses(view: &DynamicsView, q: &[f64]) -> Result<Vec<PoseCoords<f64>>, StateError> {
    check(view, q)?;
    let q = &view.coupling().positions(q);
    let mut poses: Vec<PoseCoords<f64>> = Vec::with_capacity(view.bodies().len());
    for (i, b) in view.bodies().iter().enumerate() {
        let Some(parent) = b.parent else {
            poses.push(PoseCoords::identity());
            continue;
        };
        let qi = q[i - 1];
        let motion = if b.kind.is_rotational() {
            PoseCoords {
                rotation: nalgebra::Rotation3::from_axis_angle(&b.axis, qi),
                translation: Vector3::zeros(),
            }
        } else {
            PoseCoords {
                rotation: nalgebra::Rotation3::identity(),
                translation: b.axis.into_inner() * qi,
            }
        };
        poses.push(poses[parent].compose(b.x_tree.as_coords()).compose(&motion));
    }
    Ok(poses)
}

/// Link `link`'s frame in the root frame at `q` (through the body it is merged into).
///
/// ```
/// use semdyn::model::{DynamicsView, statics::link_pose};
/// let model = semdyn::formats::read(concat!(env!("CARGO_MANIFEST_DIR"), "/models/synthetic/planar2.urdf").as_ref(), None)?;
/// let view = DynamicsView::new(&model);
/// let x = link_pose(&view, &[0.0, 0.0], model.link_id("base").unwrap())?;
/// assert_eq!(x.translation.norm(), 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`StateError`] when `q` does not fit the view.
pub fn link_pose(
    view: &DynamicsView,
    q: &[f64],
    link: LinkId,
) -> Result<PoseCoords<f64>, StateError> {
    let poses = body_poses(view, q)?;
    let placement = view.placement(link);
    Ok(poses[placement.body].compose(placement.pose.as_coords()))
}

/// The holding torques `g(q)` (N·m or N per joint, in the order of `q`): the joint
/// torques that keep the model still against its gravity, `g(q) = −Σ Jcomᵢᵀ·mᵢ·g`.
pub fn gravity_torques(view: &DynamicsView, q: &[f64]) -> Result<DVector<f64>, StateError> {
    let poses = body_poses(view, q)?;
    let n = view.bodies().len();
    // Subtree mass and first moment (m·c, root coordinates), leaves first.
    let mut mass = vec![0.0; n];
    let mut moment = vec![Vector3::zeros(); n];
    for (i, b) in view.bodies().iter().enumerate() {
        let c = b.inertia.as_coords();
        mass[i] = c.mass;
        moment[i] = poses[i].rotation * c.first_moment + poses[i].translation * c.mass;
    }
    for i in (1..n).rev() {
        let p = view.bodies()[i].parent.unwrap_or(0);
        mass[p] += mass[i];
        let m = moment[i];
        moment[p] += m;
    }
    let g = view.gravity;
    let mut tau = vec![0.0; n - 1];
    for i in 1..n {
        let b = &view.bodies()[i];
        let axis = poses[i].rotation * b.axis.into_inner();
        let origin = poses[i].translation;
        // The gravity wrench on the subtree about the joint origin: moment (Σm c − M o) × g.
        let generalized = if b.kind.is_rotational() {
            axis.dot(&(moment[i] - origin * mass[i]).cross(&g))
        } else {
            axis.dot(&(g * mass[i]))
        };
        tau[i - 1] = -generalized;
    }
    // Each coordinate holds its followers' joints too.
    Ok(view.coupling().reduce(&tau))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::roles::LinkInertia;
    use crate::model::{JointKind, JointSpec, LinkInertial, LinkSource, ModelBuilder};
    use crate::semantics::InertiaCoords;
    use nalgebra::Matrix3;

    fn pendulum(c: f64, m: f64) -> DynamicsView {
        let mut b = ModelBuilder::new("pendulum");
        let inertia = LinkInertia::assume_from_raw(InertiaCoords::from_com(
            m,
            &Vector3::new(c, 0.0, 0.0),
            &Matrix3::zeros(),
        ));
        b.link("base");
        b.link_with(
            "arm",
            LinkInertial::authored(inertia),
            LinkSource::default(),
        );
        b.joint(JointSpec::new("j", JointKind::Revolute, "base", "arm").axis(Vector3::y()));
        DynamicsView::new(&b.build().unwrap())
    }

    #[test]
    fn single_link_probe_matches_the_closed_form() {
        // docs/field-reports.md §"Numeric probes", 1: revolute about +y, CoM at +x (c), g = −9.81 z:
        // τ = −m·g·c·cos q.
        let view = pendulum(0.5, 2.0);
        for q in [0.0, 0.3, -1.2, 2.0] {
            let tau = gravity_torques(&view, &[q]).unwrap();
            let expected = -2.0 * 9.81 * 0.5 * f64::cos(q);
            assert!((tau[0] - expected).abs() < 1e-12, "q = {q}: {}", tau[0]);
        }
    }

    #[test]
    fn bad_states_are_errors() {
        let view = pendulum(0.5, 2.0);
        assert_eq!(
            gravity_torques(&view, &[0.0, 1.0]).unwrap_err(),
            StateError::Length {
                expected: 1,
                got: 2
            }
        );
        assert!(matches!(
            gravity_torques(&view, &[f64::NAN]).unwrap_err(),
            StateError::NonFinite { index: 0, .. }
        ));
    }
}
