//! Errors building a canonical model: every message names the link, joint or frame.

use thiserror::Error;

/// Why a model could not be built. Each variant names the offending element.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The model has no links.
    #[error("the model has no links")]
    Empty,
    /// A chain was asked for to a link the model does not have.
    #[error("no link `{0}` to end a chain at")]
    UnknownTip(String),
    /// A chain was asked for to the root link: a chain from the root to itself has
    /// no joint.
    #[error(
        "link `{0}` is the root: a chain from the root to it has no joint; name a link below it"
    )]
    TipIsRoot(String),
    /// A chain was asked for to a named frame: a chain ends at a link.
    #[error("`{frame}` is a named frame on link `{link}`, not a link: end the chain at `{link}`")]
    TipIsFrame {
        /// The frame named as the tip.
        frame: String,
        /// The link it is fixed to.
        link: String,
    },
    /// Two links share a name.
    #[error("link `{0}` is defined twice")]
    DuplicateLink(String),
    /// Two joints share a name.
    #[error("joint `{0}` is defined twice")]
    DuplicateJoint(String),
    /// Two attached frames share a name, or a frame shares a link's name.
    #[error("frame `{0}` is defined twice (or shares a link's name)")]
    DuplicateFrame(String),
    /// A link or a named frame takes the name of a joint's zero frame,
    /// `"<joint> zero"`: the frame where the joint's child is at `q = 0`, which the
    /// model names itself (rule G4: one name, one frame).
    #[error(
        "G4: {kind} `{name}` takes the name of joint `{joint}`'s zero frame (where its child is at q = 0); rename it"
    )]
    JointZeroName {
        /// `link` or `frame`.
        kind: &'static str,
        /// The name.
        name: String,
        /// The joint whose zero frame has that name.
        joint: String,
    },
    /// A joint names a link that does not exist.
    #[error("joint `{joint}`: {role} link `{link}` does not exist")]
    MissingLink {
        /// The joint.
        joint: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link's name.
        link: String,
    },
    /// A frame is attached to a link that does not exist.
    #[error("frame `{frame}`: link `{link}` does not exist")]
    MissingFrameLink {
        /// The frame.
        frame: String,
        /// The missing link's name.
        link: String,
    },
    /// No link is without a parent: the joints form a loop through every link.
    #[error("no root link: every link is the child of some joint (the joints {} close a loop)", .joints.join(", "))]
    NoRoot {
        /// The joints, every one of which has a child that is some other joint's
        /// parent (at most ten are listed).
        joints: Vec<String>,
    },
    /// A link, joint or frame with an empty name.
    #[error("a {kind} has an empty name{}", .near.as_ref().map(|n| format!(" (next to {n})")).unwrap_or_default())]
    EmptyName {
        /// `link`, `joint` or `frame`.
        kind: &'static str,
        /// A neighbouring element, to find it by.
        near: Option<String>,
    },
    /// A link other than the root, or a named frame, is named `"world"`: the name of
    /// the fixed world frame, which only the root link may take (rule G4).
    #[error(
        "G4: {kind} `{name}` is not the root link: the name \"world\" is the fixed world frame's, which only the root link may take; rename it"
    )]
    ReservedName {
        /// `link` or `frame`.
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// More than one link has no parent.
    #[error("more than one root link: {}", .0.join(", "))]
    MultipleRoots(Vec<String>),
    /// A link is the child of more than one joint.
    #[error("link `{link}` has more than one parent joint: {}", .joints.join(", "))]
    TwoParents {
        /// The link.
        link: String,
        /// The joints that claim it as child.
        joints: Vec<String>,
    },
    /// A joint connects a link to itself.
    #[error("joint `{joint}` connects link `{link}` to itself")]
    SelfLoop {
        /// The joint.
        joint: String,
        /// The link.
        link: String,
    },
    /// Links that cannot be reached from the root (they sit on a cycle).
    #[error("links not reachable from the root `{root}` (a kinematic loop): {}", .links.join(", "))]
    Cycle {
        /// The root link.
        root: String,
        /// The unreachable links.
        links: Vec<String>,
    },
    /// A joint type semdyn does not model (floating, planar, spherical, ...). Never
    /// turned silently into a fixed joint.
    #[error(
        "joint `{joint}`: type `{kind}` is not supported (semdyn models revolute, continuous, prismatic and fixed joints; it does not turn `{kind}` into fixed)"
    )]
    UnsupportedJoint {
        /// The joint.
        joint: String,
        /// The type as the source spells it.
        kind: String,
    },
    /// A movable joint whose axis is zero (or not finite).
    #[error("joint `{joint}`: the axis ({x}, {y}, {z}) has no direction")]
    ZeroAxis {
        /// The joint.
        joint: String,
        /// Axis x.
        x: f64,
        /// Axis y.
        y: f64,
        /// Axis z.
        z: f64,
    },
    /// A number that is NaN or infinite.
    #[error("{element}: `{field}` is {value}, not a finite number")]
    NonFinite {
        /// The element, as `link `x`` or `joint `y``.
        element: String,
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// An inertia scale factor that is not a finite positive number.
    #[error("scaling every link's inertia by {factor}: the factor must be finite and positive")]
    BadInertiaScale {
        /// The factor given.
        factor: f64,
    },
    /// A mimic joint names a joint that does not exist.
    #[error("joint `{joint}` mimics joint `{target}`, which does not exist")]
    MissingMimicTarget {
        /// The mimicking joint.
        joint: String,
        /// The named target.
        target: String,
    },
    /// A joint to hold fixed has a mimic joint following it.
    #[error("joint `{leader}` cannot be held fixed: mimic joint `{joint}` follows it")]
    MimicOfFixed {
        /// The mimic joint.
        joint: String,
        /// The joint to hold.
        leader: String,
    },
}

impl ModelError {
    /// A [`ModelError::NonFinite`] for `element`'s `field` when `value` is not finite.
    pub(crate) fn check_finite(element: &str, field: &str, value: f64) -> Result<(), ModelError> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(ModelError::NonFinite {
                element: element.to_string(),
                field: field.to_string(),
                value,
            })
        }
    }
}
