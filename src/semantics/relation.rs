//! The tags of each relation kind as runtime values ("semantic records").
//!
//! A typed relation knows its record at compile time (`Twist::<…>::TAGS`); a checked
//! relation carries it next to its coordinates. Both display it the same way, in De
//! Laet's notation: `Twist(ee|tool, link1, [world])`.

use core::fmt;

use super::tags::{BasisId, BodyId, FrameId, PointId, SourceId, Tag};

/// The kind of an acceleration (A3), as a runtime value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccelKindId {
    /// Featherstone's spatial acceleration: the derivative of the twist field.
    Spatial,
    /// The classical acceleration of the reference point, plus the angular acceleration.
    Classical,
}

impl AccelKindId {
    /// `"spatial"` or `"classical"`.
    pub const fn name(self) -> &'static str {
        match self {
            AccelKindId::Spatial => "spatial",
            AccelKindId::Classical => "classical",
        }
    }
}

impl fmt::Display for AccelKindId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Tags of `Position(of, wrt, [basis])`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PositionTags {
    /// The point whose position this is.
    pub of: PointId,
    /// The reference point.
    pub wrt: PointId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Orientation([of], [wrt])`; coordinates are in `[wrt]` (O3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct OrientationTags {
    /// The frame whose orientation this is.
    pub of: BasisId,
    /// The reference frame.
    pub wrt: BasisId,
}

/// Tags of `Pose({of}, {wrt})`; coordinates are in `wrt`'s axes (X1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PoseTags {
    /// The frame whose pose this is.
    pub of: FrameId,
    /// The reference frame.
    pub wrt: FrameId,
}

/// Tags of a motion vector `(at|of, wrt, [basis])`: twist, point velocity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MotionTags {
    /// The velocity reference point.
    pub at: PointId,
    /// The moving body.
    pub of: BodyId,
    /// The reference body.
    pub wrt: BodyId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `AngularVelocity(of, wrt, [basis])`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AngularTags {
    /// The moving body.
    pub of: BodyId,
    /// The reference body.
    pub wrt: BodyId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Acceleration(at|of, wrt, [basis], kind)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AccelerationTags {
    /// The motion tags.
    pub motion: MotionTags,
    /// Spatial or classical (A3).
    pub kind: AccelKindId,
}

/// Tags of a force vector `(at|on by by, [basis])`: wrench, moment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct WrenchTags {
    /// The reference point (moments are taken about it).
    pub at: PointId,
    /// The body acted on.
    pub on: BodyId,
    /// Who exerts it.
    pub by: SourceId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Force(on by by, [basis])`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ForceTags {
    /// The body acted on.
    pub on: BodyId,
    /// Who exerts it.
    pub by: SourceId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Inertia(of, about, [basis])`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct InertiaTags {
    /// The body.
    pub of: BodyId,
    /// The point the inertia is taken about.
    pub about: PointId,
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Gravity([basis])`: the field has only a basis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GravityTags {
    /// The coordinate basis.
    pub basis: BasisId,
}

/// Tags of `Rigid(a, b)`: body `a` is rigidly attached to body `b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RigidTags {
    /// The attached body.
    pub a: BodyId,
    /// The body it is attached to.
    pub b: BodyId,
}

/// The tags of any relation, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Relation {
    /// A position.
    Position(PositionTags),
    /// An orientation.
    Orientation(OrientationTags),
    /// A pose.
    Pose(PoseTags),
    /// A twist.
    Twist(MotionTags),
    /// A point velocity (linear part of a twist).
    PointVelocity(MotionTags),
    /// An angular velocity (angular part of a twist).
    AngularVelocity(AngularTags),
    /// An acceleration.
    Acceleration(AccelerationTags),
    /// A wrench.
    Wrench(WrenchTags),
    /// A moment (moment part of a wrench).
    Moment(WrenchTags),
    /// A force (force part of a wrench).
    Force(ForceTags),
    /// A spatial momentum.
    Momentum(MotionTags),
    /// A spatial inertia.
    Inertia(InertiaTags),
    /// A rigid-attachment proof.
    Rigid(RigidTags),
    /// A joint's motion subspace (twist per unit rate).
    MotionSubspace(MotionTags),
    /// The gravitational field.
    Gravity(GravityTags),
}

impl Relation {
    /// Every tag of the relation, in the order of its tags record (crate-internal: the
    /// boundary compares them one by one to name an aliased marker, G4).
    pub(crate) fn tags(&self) -> Vec<Tag> {
        let motion = |t: &MotionTags| vec![t.at.tag(), t.of.tag(), t.wrt.tag(), t.basis.tag()];
        match self {
            Relation::Position(t) => vec![t.of.tag(), t.wrt.tag(), t.basis.tag()],
            Relation::Orientation(t) => vec![t.of.tag(), t.wrt.tag()],
            Relation::Pose(t) => {
                let mut all = Vec::with_capacity(8);
                for f in [t.of, t.wrt] {
                    all.extend([f.tag(), f.origin().tag(), f.axes().tag(), f.body().tag()]);
                }
                all
            }
            Relation::Twist(t)
            | Relation::PointVelocity(t)
            | Relation::Momentum(t)
            | Relation::MotionSubspace(t) => motion(t),
            Relation::AngularVelocity(t) => vec![t.of.tag(), t.wrt.tag(), t.basis.tag()],
            Relation::Acceleration(t) => motion(&t.motion),
            Relation::Wrench(t) | Relation::Moment(t) => {
                vec![t.at.tag(), t.on.tag(), t.by.tag(), t.basis.tag()]
            }
            Relation::Force(t) => vec![t.on.tag(), t.by.tag(), t.basis.tag()],
            Relation::Inertia(t) => vec![t.of.tag(), t.about.tag(), t.basis.tag()],
            Relation::Rigid(t) => vec![t.a.tag(), t.b.tag()],
            Relation::Gravity(t) => vec![t.basis.tag()],
        }
    }
}

impl fmt::Display for Relation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Relation::Position(t) => write!(f, "Position({}, {}, [{}])", t.of, t.wrt, t.basis),
            Relation::Orientation(t) => write!(f, "Orientation([{}], [{}])", t.of, t.wrt),
            Relation::Pose(t) => write!(f, "Pose({{{}}}, {{{}}})", t.of, t.wrt),
            Relation::Twist(t) => write!(f, "Twist({}|{}, {}, [{}])", t.at, t.of, t.wrt, t.basis),
            Relation::PointVelocity(t) => write!(
                f,
                "PointVelocity({}|{}, {}, [{}])",
                t.at, t.of, t.wrt, t.basis
            ),
            Relation::AngularVelocity(t) => {
                write!(f, "AngularVelocity({}, {}, [{}])", t.of, t.wrt, t.basis)
            }
            Relation::Acceleration(t) => write!(
                f,
                "Acceleration({}|{}, {}, [{}], {})",
                t.motion.at, t.motion.of, t.motion.wrt, t.motion.basis, t.kind
            ),
            Relation::Wrench(t) => {
                write!(f, "Wrench({}|{} by {}, [{}])", t.at, t.on, t.by, t.basis)
            }
            Relation::Moment(t) => {
                write!(f, "Moment({}|{} by {}, [{}])", t.at, t.on, t.by, t.basis)
            }
            Relation::Force(t) => write!(f, "Force({} by {}, [{}])", t.on, t.by, t.basis),
            Relation::Momentum(t) => {
                write!(f, "Momentum({}|{}, {}, [{}])", t.at, t.of, t.wrt, t.basis)
            }
            Relation::Inertia(t) => write!(f, "Inertia({}, {}, [{}])", t.of, t.about, t.basis),
            Relation::Rigid(t) => write!(f, "Rigid({}, {})", t.a, t.b),
            Relation::MotionSubspace(t) => write!(
                f,
                "MotionSubspace({}|{}, {}, [{}])",
                t.at, t.of, t.wrt, t.basis
            ),
            Relation::Gravity(t) => write!(f, "Gravity([{}])", t.basis),
        }
    }
}
