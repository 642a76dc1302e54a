//! Joints of the canonical model.

use nalgebra::{Unit, Vector3};

use super::roles::JointOrigin;
use crate::checked::DynPose;
use crate::semantics::{PoseCoords, PoseTags};

/// Index of a link in [`Model::links`](super::Model::links) (topological order, the
/// root is 0).
pub type LinkId = usize;
/// Index of a joint in [`Model::joints`](super::Model::joints); joint `j` is the
/// parent joint of link `j + 1`.
pub type JointId = usize;

/// The joint types the canonical model represents.
///
/// Floating, planar and spherical joints are refused with
/// [`ModelError::UnsupportedJoint`](super::ModelError::UnsupportedJoint), never
/// turned into fixed joints (the silent KDL and `k` behaviour, FIELD-REPORTS B4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis, between limits.
    Revolute,
    /// Rotation about the axis, without limits.
    Continuous,
    /// Translation along the axis.
    Prismatic,
    /// No motion: the child is rigidly attached to the parent.
    Fixed,
}

impl JointKind {
    /// The URDF spelling.
    pub const fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        }
    }

    /// Whether the joint has a degree of freedom.
    pub const fn is_movable(self) -> bool {
        !matches!(self, JointKind::Fixed)
    }

    /// Whether the degree of freedom is a rotation.
    pub const fn is_rotational(self) -> bool {
        matches!(self, JointKind::Revolute | JointKind::Continuous)
    }

    /// Parses a URDF joint type; unknown and unsupported types are an error naming
    /// `joint`.
    pub fn parse(joint: &str, kind: &str) -> Result<JointKind, super::ModelError> {
        match kind {
            "revolute" => Ok(JointKind::Revolute),
            "continuous" => Ok(JointKind::Continuous),
            "prismatic" => Ok(JointKind::Prismatic),
            "fixed" => Ok(JointKind::Fixed),
            other => Err(super::ModelError::UnsupportedJoint {
                joint: joint.to_string(),
                kind: other.to_string(),
            }),
        }
    }
}

/// Position, effort and velocity limits of a joint, in SI units (rad or m, N·m or N,
/// rad/s or m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower position limit.
    pub lower: f64,
    /// Upper position limit.
    pub upper: f64,
    /// Effort limit.
    pub effort: f64,
    /// Velocity limit.
    pub velocity: f64,
}

/// `q_joint = multiplier · q_target + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    /// The joint mimicked.
    pub joint: String,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset (URDF default 0).
    pub offset: f64,
}

/// Viscous damping and Coulomb friction as authored (URDF `<dynamics>`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointDynamics {
    /// Viscous damping, N·m·s/rad or N·s/m.
    pub damping: f64,
    /// Coulomb friction, N·m or N.
    pub friction: f64,
}

/// What the source said about a joint before canonicalisation, kept for the lint.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct JointSource {
    /// The axis as authored (before normalisation); `None` when the source has no
    /// axis of its own (a DH or KDL `RotZ` joint).
    pub authored_axis: Option<Vector3<f64>>,
    /// The origin as authored roll-pitch-yaw, when the source uses rpy.
    pub origin_rpy: Option<[f64; 3]>,
}

/// A joint: the motion of link `child` relative to link `parent`.
///
/// The child link's frame *is* the joint frame: at `q = 0` it sits at
/// [`origin`](Self::origin) in the parent's frame, and the joint moves it about (or
/// along) [`axis`](Self::axis), a unit vector in the child's own frame through its
/// origin: `X_parent_child(q) = origin · Rot(axis, q)` or `origin · Trans(axis·q)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// The type.
    pub kind: JointKind,
    /// The parent link.
    pub parent: LinkId,
    /// The child link (always `index + 1`).
    pub child: LinkId,
    /// The child link's frame relative to the parent link's frame at `q = 0`
    /// ([`origin`](Self::origin) names both links).
    pub(crate) origin: JointOrigin,
    /// The tags of the origin: the child link's frame, the parent link's frame.
    pub(crate) origin_tags: PoseTags,
    /// The unit axis in the child frame (x for fixed joints, as URDF's default).
    pub axis: Unit<Vector3<f64>>,
    /// Limits, when authored.
    pub limits: Option<Limits>,
    /// Mimic relation, when authored (reported; dynamics treats the joint as free).
    pub mimic: Option<Mimic>,
    /// Damping and friction, when authored.
    pub dynamics: Option<JointDynamics>,
    /// What the source said, for the lint.
    pub source: JointSource,
}

impl Joint {
    /// The child link's frame relative to the parent link's frame at `q = 0`, as a
    /// checked pose tagged with both links: another joint's origin does not chain with
    /// it (X2), and it types only as this joint's (`try_typed`, G3).
    pub fn origin(&self) -> DynPose {
        DynPose::assume_from_raw(self.origin_tags, *self.origin.as_coords())
    }

    /// The raw coordinates of [`origin`](Self::origin) (escape hatch).
    pub fn origin_coords(&self) -> &PoseCoords {
        self.origin.as_coords()
    }
}
