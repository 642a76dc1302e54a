//! Operands: what an operation accepts as an argument, by kind of relation.
//!
//! Every typed operation takes its arguments as `R: TwistOperand` (and so on), not as a
//! `Twist<A, B, C, D>` spelled in the signature, and puts the rule witnesses on the
//! operand's tags (`R::At: T2Point<At>`). Two things follow:
//!
//! - A wrong argument is refused by a rule, never by a bare type mismatch: a
//!   [`Term`](super::Term) where an acceleration is needed names A1, an `Orientation`
//!   where a `Pose` is needed names T5, and a relation whose tags disagree names the
//!   tag and the rule, even when the result is written with a type annotation (the
//!   compiler cannot read the argument's tags off the annotation, so it checks the
//!   witness).
//! - The result's tags are derived from the operands' tags ([`Twist::compose`] returns
//!   `Twist<At, R::Of, Wrt, In>`), as the rules state them.
//!
//! The traits are sealed; each has one implementation for its relation and one for the
//! uninhabited [`Unmatched`] (which keeps the compiler from guessing an argument's type
//! from the only implementation, and so from reporting a mismatch instead of a rule).
//!
//! [`Twist::compose`]: super::Twist::compose

use nalgebra::{Rotation3, Vector3};

use super::assertions::{Rigid, World};
use super::coords::{ForceCoords, InertiaCoords, MotionCoords, PoseCoords, Real};
use super::kind::{AccelKind, Spatial};
use super::tags::{Basis, Body, Frame, Net, Point, Source};

pub use super::rules::Unmatched;

pub(crate) mod sealed {
    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not one of semdyn's relations: operands are sealed",
        label = "not a relation",
        note = "build relations with the operations (or assume_from_raw); operand traits cannot be implemented outside semdyn"
    )]
    pub trait Sealed {}
}

macro_rules! operand {
    (
        $(#[$m:meta])*
        $trait:ident for $ty:ident [$($g:ident: $gb:path = $dummy:ty),*] $coords:ident,
        message: $message:literal, label: $label:literal, note: $note:literal $(,)?
    ) => {
        $(#[$m])*
        #[doc = concat!("\n\nImplemented by [`", stringify!($ty), "`](crate::semantics::", stringify!($ty), ") (beside it).")]
        #[diagnostic::on_unimplemented(message = $message, label = $label, note = $note)]
        pub trait $trait: sealed::Sealed {
            $(
                #[doc = concat!("The operand's `", stringify!($g), "` tag.")]
                type $g: $gb;
            )*
            /// The scalar type.
            type Scalar: Real;
            /// The operand's coordinates.
            #[doc(hidden)]
            fn operand_coords(&self) -> &$coords<Self::Scalar>;
        }

        #[diagnostic::do_not_recommend]
        impl $trait for Unmatched {
            $(type $g = $dummy;)*
            type Scalar = f64;
            fn operand_coords(&self) -> &$coords<f64> {
                match *self {}
            }
        }

        // A borrowed relation is the same operand (`a + &b`, `&a + &b`).
        impl<'a, X: $trait> $trait for &'a X {
            $(type $g = X::$g;)*
            type Scalar = X::Scalar;
            #[inline(always)]
            fn operand_coords(&self) -> &$coords<Self::Scalar> {
                (**self).operand_coords()
            }
        }
    };
}

/// Implements relation `$ty`'s operand trait, written beside the relation.
macro_rules! impl_operand {
    ($trait:ident for $ty:ident [$($g:ident: $gb:path),*] $coords:ty) => {
        impl<$($g: $gb,)* T: $crate::semantics::Real> $crate::semantics::operand::sealed::Sealed
            for $ty<$($g,)* T>
        {
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> $crate::semantics::operand::$trait
            for $ty<$($g,)* T>
        {
            $(type $g = $g;)*
            type Scalar = T;
            #[inline(always)]
            fn operand_coords(&self) -> &$coords {
                self.as_coords()
            }
        }
    };
}

pub(crate) use impl_operand;

impl sealed::Sealed for Unmatched {}
impl<X: sealed::Sealed> sealed::Sealed for &X {}

/// `Vector3` as a coordinate kind of its own name, for the macro.
type Vector<T> = Vector3<T>;
/// `Rotation3` likewise.
type Rotation<T> = Rotation3<T>;

operand! {
    /// A [`Position`](super::Position) as an argument (`change_point`, `change_ref_point`, `compose`,
    /// `from_parts`).
    PositionOperand for Position [Of: Point = World, Wrt: Point = World, In: Basis = World] Vector,
    message: "P5/T4/F2/I2: `{Self}` is not a Position: this operation takes the position between two points",
    label: "not a Position",
    note: "pass Position<New, Current, In> (the new point relative to the current one, in the relation's basis)",
}

operand! {
    /// An [`Orientation`](super::Orientation) as an argument (`express_in`, `compose`, `from_parts`).
    OrientationOperand for Orientation [Of: Basis = World, Wrt: Basis = World] Rotation,
    message: "P7/T5/F3/I2: `{Self}` is not an Orientation: express_in takes the orientation of the current basis relative to the new one",
    label: "not an Orientation",
    note: "pass Orientation<CurrentBasis, NewBasis>; a Pose also moves the point: use transform_by for it",
}

operand! {
    /// A [`Pose`](super::Pose) as an argument (`transform_by`, `compose`).
    PoseOperand for Pose [Of: Frame = World, Wrt: Frame = World] PoseCoords,
    message: "X2/T5/F3: `{Self}` is not a Pose: transform_by and compose take the pose of one frame relative to another",
    label: "not a Pose",
    note: "pass Pose<Src, Dst> with Src's origin at the relation's point and Src's axes its basis; an Orientation only changes the basis: use express_in for it",
}

operand! {
    /// A [`Twist`](super::Twist) as an argument (`compose`, `cross_motion`, `newton_euler`,
    /// `compose_moving`, `to_classical`, `momentum`).
    TwistOperand for Twist [At: Point = World, Of: Body = World, Wrt: Body = World, In: Basis = World] MotionCoords,
    message: "T2/A1/I1: `{Self}` is not a Twist: this operation takes the twist of a body",
    label: "not a Twist",
    note: "pass a Twist<At, Of, Wrt, In>; an acceleration, a Term or a MotionSubspace is not a twist (a subspace times its rate is)",
}

operand! {
    /// A [`PointVelocity`](super::PointVelocity) as an argument (`compose`, `Twist::from_parts`).
    PointVelocityOperand for PointVelocity [At: Point = World, Of: Body = World, Wrt: Body = World, In: Basis = World] Vector,
    message: "V2/T3: `{Self}` is not a PointVelocity",
    label: "not a PointVelocity",
    note: "pass the velocity of a point of a body (Twist::linear())",
}

operand! {
    /// An [`AngularVelocity`](super::AngularVelocity) as an argument (`compose`, `Twist::from_parts`,
    /// `change_point_with`).
    AngularVelocityOperand for AngularVelocity [Of: Body = World, Wrt: Body = World, In: Basis = World] Vector,
    message: "W2/T3/A3: `{Self}` is not an AngularVelocity",
    label: "not an AngularVelocity",
    note: "pass the angular velocity of a body (Twist::angular())",
}

operand! {
    /// An [`Acceleration`](super::Acceleration) as an argument (`compose_moving`, `newton_euler`).
    AccelerationOperand for Acceleration [At: Point = World, Of: Body = World, Wrt: Body = World, In: Basis = World, K: AccelKind = Spatial] MotionCoords,
    message: "A1/I1: `{Self}` is not an acceleration: a Term (the coupling term v × vJ alone) or a twist cannot stand for one",
    label: "not an Acceleration",
    note: "pass the whole acceleration (compose_moving adds the coupling term itself); a term only adds to another term",
}

operand! {
    /// A [`Wrench`](super::Wrench) as an argument (`+`, `dot`, `power`, `backward_step`).
    WrenchOperand for Wrench [At: Point = World, On: Body = World, By: Source = Net, In: Basis = World] ForceCoords,
    message: "F1/F4: `{Self}` is not a Wrench: a Term (the gyroscopic term alone) or a momentum cannot stand for one",
    label: "not a Wrench",
    note: "pass a Wrench<At, On, By, In>; Newton–Euler adds the gyroscopic term itself",
}

operand! {
    /// A [`Moment`](super::Moment) as an argument (`Wrench::from_parts`).
    MomentOperand for Moment [At: Point = World, On: Body = World, By: Source = Net, In: Basis = World] Vector,
    message: "F1: `{Self}` is not a Moment",
    label: "not a Moment",
    note: "pass the moment part of a wrench (Wrench::moment())",
}

operand! {
    /// A [`Force`](super::Force) as an argument (`Wrench::from_parts`).
    ForceOperand for Force [On: Body = World, By: Source = Net, In: Basis = World] Vector,
    message: "F1: `{Self}` is not a Force",
    label: "not a Force",
    note: "pass the force part of a wrench (Wrench::force())",
}

operand! {
    /// An [`Inertia`](super::Inertia) as an argument (`+`).
    InertiaOperand for Inertia [Of: Body = World, About: Point = World, In: Basis = World] InertiaCoords,
    message: "I2: `{Self}` is not an Inertia",
    label: "not an Inertia",
    note: "inertias add only to inertias of one body, about one point, in one basis",
}

operand! {
    /// A [`Momentum`](super::Momentum) as an argument (`cross_force`).
    MomentumOperand for Momentum [At: Point = World, Of: Body = World, Wrt: Body = World, In: Basis = World] ForceCoords,
    message: "T8: `{Self}` is not a Momentum: cross_force takes the momentum of the same motion",
    label: "not a Momentum",
    note: "pass inertia.momentum(&twist)",
}

operand! {
    /// A [`MotionSubspace`](super::MotionSubspace) as an argument.
    MotionSubspaceOperand for MotionSubspace [At: Point = World, Of: Body = World, Wrt: Body = World, In: Basis = World] MotionCoords,
    message: "T2/F4: `{Self}` is not a MotionSubspace (the twist of a joint per unit rate)",
    label: "not a MotionSubspace",
    note: "pass the joint's motion subspace S",
}

/// A [`Rigid`] proof as an argument (`rebase_rigid`, `rebody_rigid`, `lump_into`,
/// `then`).
#[diagnostic::on_unimplemented(
    message = "T6/I2: `{Self}` is not a Rigid proof: relabelling a body without changing numbers needs one",
    label = "not a Rigid proof",
    note = "pass Rigid<Current, New>: from a fixed joint, Rigid::same_body(), or the unsafe assertion Rigid::assume()"
)]
pub trait RigidOperand: sealed::Sealed {
    /// The attached body.
    type A: Body;
    /// The body it is attached to.
    type B: Body;
}

impl<A: Body, B: Body> sealed::Sealed for Rigid<A, B> {}

impl<A: Body, B: Body> RigidOperand for Rigid<A, B> {
    type A = A;
    type B = B;
}

#[diagnostic::do_not_recommend]
impl RigidOperand for Unmatched {
    type A = World;
    type B = World;
}

/// An acceleration of a body at rest ([`AtRest`](super::AtRest)) as an argument
/// (`newton_euler_at_rest`).
#[diagnostic::on_unimplemented(
    message = "I1: `{Self}` is not an acceleration at rest: Newton–Euler drops its gyroscopic term only for a body whose twist is zero",
    label = "not proven at rest",
    note = "use newton_euler(&twist, &acceleration), or an AtRest acceleration (AtRest::new checks the twist)"
)]
pub trait AtRestOperand: sealed::Sealed {
    /// The acceleration's point.
    type At: Point;
    /// The body.
    type Of: Body;
    /// The reference body.
    type Wrt: Body;
    /// The basis.
    type In: Basis;
    /// The kind.
    type K: AccelKind;
    /// The scalar type.
    type Scalar: Real;
    /// The acceleration's coordinates.
    #[doc(hidden)]
    fn operand_coords(&self) -> &MotionCoords<Self::Scalar>;
}

#[diagnostic::do_not_recommend]
impl AtRestOperand for Unmatched {
    type At = World;
    type Of = World;
    type Wrt = World;
    type In = World;
    type K = Spatial;
    type Scalar = f64;
    fn operand_coords(&self) -> &MotionCoords<f64> {
        match *self {}
    }
}
