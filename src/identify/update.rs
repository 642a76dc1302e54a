//! An identified parameter vector written back into the prior's model: each moving
//! body's inertia, each joint's friction.
//!
//! - **Bodies.** The regressor's body `i` is a movable joint's child link merged with
//!   every link fixed to it ([`DynamicsView`]). Identification sees the merged body
//!   only, so the links fixed to it keep their prior inertia and the moving link
//!   takes the rest: `own = identified − (merged prior − own prior)`, all about the
//!   link's origin in its axes (the body frame is the link's frame).
//! - **Friction.** A joint coordinate's Coulomb torque and viscous coefficient become
//!   its joint's `friction` and `damping` (URDF's `<dynamics>`; a mimic joint's
//!   follower keeps its own).
//! - **Armature** has no place in the model formats semdyn writes; [`Updated::armature`]
//!   returns it for the report.
//!
//! ```
//! use nalgebra::DVector;
//! use semdyn::identify::stack::{FrictionTerms, Terms};
//! use semdyn::identify::update::with_parameters;
//! use semdyn::model::DynamicsView;
//! let model = semdyn::youbot::reference::store_model()?;
//! let view = DynamicsView::new(&model);
//! let terms = Terms { friction: FrictionTerms::Coulomb, armature: false };
//! let parameters = terms.parameters(&view);
//! let mut pi = DVector::zeros(parameters.len());
//! pi.rows_mut(0, 50).copy_from(&semdyn::dynamics::regressor::parameters(&view));
//! pi[0] *= 1.1; // body 1's mass
//! pi[50] = 0.8; // J1's Coulomb torque
//! let updated = with_parameters(&model, &parameters, &pi)?;
//! let again = semdyn::dynamics::regressor::parameters(&DynamicsView::new(&updated.model));
//! assert!((again[0] - pi[0]).abs() < 1e-12);
//! let j1 = updated.model.movable_joints().next().unwrap();
//! assert_eq!(j1.dynamics.map(|d| d.friction), Some(0.8));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use nalgebra::{DVector, Matrix3, Vector3};

use super::stack::Parameter;
use crate::model::joint::JointDynamics;
use crate::model::link::LinkInertial;
use crate::model::{DynamicsView, Model};
use crate::semantics::InertiaCoords;

/// Why parameters could not be written into a model.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum UpdateError {
    /// The parameters are not a stack's of this model.
    #[error("{found} parameters for a model whose stack has {expected} body parameters")]
    Parameters {
        /// The model's body parameters (ten per moving body).
        expected: usize,
        /// The parameter vector's.
        found: usize,
    },
}

/// The model with the identified parameters, and what it cannot hold.
#[derive(Clone, Debug)]
pub struct Updated {
    /// The model.
    pub model: Model,
    /// Each joint coordinate's armature \[kg·m²\] (0 when not identified).
    pub armature: Vec<f64>,
}

/// `model` with `pi` (a stack's full vector, `parameters` its columns) written in
/// (see the [module docs](self)).
///
/// # Errors
/// [`UpdateError::Parameters`] when `parameters` and `pi` do not match the model.
pub fn with_parameters(
    model: &Model,
    parameters: &[Parameter],
    pi: &DVector<f64>,
) -> Result<Updated, UpdateError> {
    let view = DynamicsView::new(model);
    let bodies = view.bodies();
    let body_count = parameters
        .iter()
        .filter(|p| matches!(p, Parameter::Body { .. }))
        .count();
    if pi.len() != parameters.len() || body_count != 10 * (bodies.len() - 1) {
        return Err(UpdateError::Parameters {
            expected: 10 * (bodies.len() - 1),
            found: body_count,
        });
    }
    let mut out = model.clone();
    let dof = view.dof();
    let mut armature = vec![0.0; dof];
    let mut friction: Vec<Option<JointDynamics>> = vec![None; dof];
    let mut values: Vec<[f64; 10]> = vec![[0.0; 10]; bodies.len()];
    for (p, v) in parameters.iter().zip(pi.iter()) {
        match *p {
            Parameter::Body { body, k } => values[body][k] = *v,
            Parameter::Coulomb { joint } => {
                friction[joint]
                    .get_or_insert(JointDynamics {
                        damping: 0.0,
                        friction: 0.0,
                    })
                    .friction = *v;
            }
            Parameter::Viscous { joint } => {
                friction[joint]
                    .get_or_insert(JointDynamics {
                        damping: 0.0,
                        friction: 0.0,
                    })
                    .damping = *v;
            }
            Parameter::Armature { joint } => armature[joint] = *v,
        }
    }
    for (b, body) in bodies.iter().enumerate().skip(1) {
        let own = model.link(body.link).inertial.effective();
        let merged = body.inertia_coords();
        let v = &values[b];
        let identified = InertiaCoords {
            mass: v[0],
            first_moment: Vector3::new(v[1], v[2], v[3]),
            rotational: Matrix3::new(v[4], v[5], v[6], v[5], v[7], v[8], v[6], v[8], v[9]),
        };
        // The links fixed to the body keep their share.
        let rest = InertiaCoords {
            mass: merged.mass - own.mass,
            first_moment: merged.first_moment - own.first_moment,
            rotational: merged.rotational - own.rotational,
        };
        let written = InertiaCoords {
            mass: identified.mass - rest.mass,
            first_moment: identified.first_moment - rest.first_moment,
            rotational: identified.rotational - rest.rotational,
        };
        out.assume_inertial(body.link, LinkInertial::Authored(written));
    }
    let coordinates: Vec<usize> = model
        .movable_joints()
        .filter_map(|j| model.joints().iter().position(|k| std::ptr::eq(k, j)))
        .collect();
    for (j, d) in friction.into_iter().enumerate() {
        if let (Some(d), Some(&id)) = (d, coordinates.get(j)) {
            *out.joint_mut(id).dynamics = Some(d);
        }
    }
    Ok(Updated {
        model: out,
        armature,
    })
}
