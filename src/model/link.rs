//! Links of the canonical model and their inertial data.

use nalgebra::{Matrix3, Rotation3, Vector3};

use super::joint::JointId;
use super::roles::LinkInertia;
use crate::semantics::InertiaCoords;

/// The inertial data of a link, keeping *absent* apart from an authored zero
/// (FIELD-REPORTS D1: consumers fill an absent inertial differently).
#[derive(Clone, Debug, PartialEq)]
pub enum Inertial {
    /// The source has no inertial for this link. semdyn treats it as massless and
    /// the lint reports what each other consumer will assume.
    Absent,
    /// The authored inertia (possibly all zero), about the link origin in link axes.
    Authored(LinkInertia),
}

impl Inertial {
    /// The inertia semdyn's dynamics uses: zero when absent.
    pub fn effective(&self) -> LinkInertia {
        match self {
            Inertial::Absent => LinkInertia::assume_from_raw(InertiaCoords::zero()),
            Inertial::Authored(i) => *i,
        }
    }

    /// Whether the source authored an inertial.
    pub fn is_authored(&self) -> bool {
        matches!(self, Inertial::Authored(_))
    }

    /// The mass, zero when absent.
    pub fn mass(&self) -> f64 {
        self.effective().mass()
    }
}

/// An axis-aligned box in the link frame (m): the extent of a link's geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min: Vector3<f64>,
    /// Upper corner.
    pub max: Vector3<f64>,
}

impl Aabb {
    /// The box around one point.
    pub fn point(p: Vector3<f64>) -> Aabb {
        Aabb { min: p, max: p }
    }

    /// The smallest box holding both.
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.inf(&o.min),
            max: self.max.sup(&o.max),
        }
    }

    /// Edge lengths.
    pub fn size(&self) -> Vector3<f64> {
        self.max - self.min
    }

    /// Whether `p` lies inside, with `margin` (m) on every side.
    pub fn contains(&self, p: &Vector3<f64>, margin: f64) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] - margin && p[i] <= self.max[i] + margin)
    }
}

/// What the source said about a link before canonicalisation, kept for the lint.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct LinkSource {
    /// The orientation of the authored inertia axes relative to the link frame, when
    /// it is not the identity (URDF inertial rpy, principal axes of a table).
    pub inertial_axes: Option<Rotation3<f64>>,
    /// The rotational inertia about the CoM as authored, in the authored axes.
    pub authored_tensor: Option<Matrix3<f64>>,
    /// The bounding box of the link's visual and collision primitives (meshes are
    /// not read), in the link frame.
    pub geometry: Option<Aabb>,
    /// Whether the link has any visual or collision element (mesh included).
    pub has_geometry: bool,
}

/// A link: a rigid body with a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The link's name.
    pub name: String,
    /// Inertial data about the link origin, in link axes.
    pub inertial: Inertial,
    /// The joint whose child this link is; `None` for the root.
    pub parent_joint: Option<JointId>,
    /// What the source said, for the lint.
    pub source: LinkSource,
}
