//! Typed geometric relations: the semantic tags live in the types.
//!
//! Every relation is a thin wrapper of its raw coordinates ([`coords`]) plus zero-sized
//! tag parameters in De Laet order, coordinate basis last, scalar `T = f64` after:
//!
//! | type | parameters | De Laet | Drake |
//! |---|---|---|---|
//! | [`Position`] | `<Of: Point, Wrt: Point, In: Basis>` | `Position(Of, Wrt, [In])` | `p_WrtOf_In` |
//! | [`Orientation`] | `<Of: Basis, Wrt: Basis>` | `Orientation([Of], [Wrt])` | `R_WrtOf` |
//! | [`Pose`] | `<Of: Frame, Wrt: Frame>` | `Pose({Of}, {Wrt})` | `X_WrtOf` |
//! | [`Twist`] | `<At: Point, Of: Body, Wrt: Body, In: Basis>` | `Twist(At\|Of, Wrt, [In])` | `V_WrtOf_In` |
//! | [`PointVelocity`] | `<At, Of, Wrt, In>` | `TranslationalVelocity(At\|Of, Wrt, [In])` | `v_WrtAt_In` |
//! | [`AngularVelocity`] | `<Of, Wrt, In>` | `RotationalVelocity(Of, Wrt, [In])` | `w_WrtOf_In` |
//! | [`Acceleration`] | `<At, Of, Wrt, In, K = Spatial>` | `Acceleration(At\|Of, Wrt, [In])` | `A_WrtOf_In` |
//! | [`Wrench`] | `<At: Point, On: Body, By: Source, In: Basis>` | `Wrench(At\|On by By, [In])` | `F_OnAt_In` |
//! | [`Moment`], [`Force`] | `<At, On, By, In>`, `<On, By, In>` | parts of a wrench | `τ_OnAt_In`, `f_On_In` |
//! | [`Inertia`] | `<Of: Body, About: Point, In: Basis>` | `Inertia(Of, About, [In])` | `M_OfAbout_In` |
//! | [`Momentum`] | `<At, Of, Wrt, In>` | `I·Twist(At\|Of, Wrt, [In])` | `L_WrtOf_In` |
//! | [`MotionSubspace`] | `<At, Of, Wrt, In>` | a joint's twist per unit rate | `S` (Featherstone) |
//! | [`Gravity`] | `<In>` | the free-fall acceleration | `g_In` |
//!
//! Each operation names its rule in [`rules`]; a violation is a compile error naming
//! the rule (see `docs/NOTATION.md`, rendered as [`crate::notation`]). Operations take
//! their arguments as [`operand`]s, so a wrong argument is refused by a rule even when
//! the result is annotated; the plausible operations that have no meaning are refused
//! by rule too ([`refusal`]). Two wrappers carry a premise: a [`Term`] is a part of a
//! relation, never the whole; an [`AtRest`] acceleration is that of a body with zero
//! twist.

pub(crate) mod macros;

pub mod acceleration;
pub mod assertions;
pub mod coords;
pub mod gravity;
pub mod inertia;
pub mod kind;
pub mod operand;
pub mod orientation;
pub mod pose;
pub mod position;
pub mod refusal;
pub mod relation;
pub mod rest;
pub mod rules;
pub mod subspace;
pub mod tags;
pub mod term;
pub mod trig;
pub mod twist;
pub mod wrench;

pub use acceleration::{AccelKind, Acceleration, Classical, Spatial};
pub use assertions::{Rigid, World};
pub use coords::{ForceCoords, InertiaCoords, MotionCoords, PoseCoords, Real};
pub use gravity::Gravity;
pub use inertia::{Inertia, Momentum};
pub use orientation::Orientation;
pub use pose::Pose;
pub use position::Position;
pub use relation::{
    AccelKindId, AccelerationTags, AngularTags, ForceTags, GravityTags, InertiaTags, MotionTags,
    OrientationTags, PoseTags, PositionTags, Relation, RigidTags, WrenchTags,
};
pub use rest::AtRest;
pub use rules::{Check, Enforcement, RULES, Rule, RuleId};
pub use subspace::MotionSubspace;
pub use tags::{
    Basis, BasisId, Body, BodyId, Contribution, Frame, FrameId, FrameInfo, Inertial, Marker,
    MarkerType, Net, Partial, Point, PointId, Source, SourceId, Tag, TagId, TagInfo, TagKind,
};
pub use term::Term;
pub use twist::{AngularVelocity, PointVelocity, Twist};
pub use wrench::{Force, Moment, NetWrench, PartialWrench, Wrench};

/// Zero cost, part one: every typed relation has exactly the size and alignment of its
/// raw storage (the tags are zero-sized). Checked at compile time.
mod layout {
    use core::mem::{align_of, size_of};

    use nalgebra::{Rotation3, Vector3};

    use super::*;

    type W = World;

    macro_rules! same_layout {
        ($($typed:ty => $raw:ty;)*) => {$(
            const _: () = assert!(size_of::<$typed>() == size_of::<$raw>());
            const _: () = assert!(align_of::<$typed>() == align_of::<$raw>());
        )*};
    }

    same_layout! {
        Position<W, W, W> => Vector3<f64>;
        Position<W, W, W, f32> => Vector3<f32>;
        Orientation<W, W> => Rotation3<f64>;
        Pose<W, W> => PoseCoords<f64>;
        Pose<W, W> => [f64; 12];
        Twist<W, W, W, W> => MotionCoords<f64>;
        Twist<W, W, W, W> => [f64; 6];
        PointVelocity<W, W, W, W> => Vector3<f64>;
        AngularVelocity<W, W, W> => Vector3<f64>;
        Acceleration<W, W, W, W> => MotionCoords<f64>;
        Acceleration<W, W, W, W, Classical> => MotionCoords<f64>;
        Wrench<W, W, Net, W> => ForceCoords<f64>;
        Wrench<W, W, Net, W> => [f64; 6];
        Moment<W, W, Net, W> => Vector3<f64>;
        Force<W, Net, W> => Vector3<f64>;
        Inertia<W, W, W> => InertiaCoords<f64>;
        Inertia<W, W, W> => [f64; 13];
        Momentum<W, W, W, W> => ForceCoords<f64>;
        MotionSubspace<W, W, W, W> => MotionCoords<f64>;
        Gravity<W> => Vector3<f64>;
        AtRest<Acceleration<W, W, W, W>> => MotionCoords<f64>;
        Rigid<W, W> => ();
    }
}
