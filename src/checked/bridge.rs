//! The bridges between the typed and the checked worlds: `erase()` and `try_typed()`.
//!
//! `erase()` attaches the markers' runtime tags (their `const TAG`s) and cannot fail.
//! `try_typed::<…>()` compares the value's tags with the requested type's once, at the
//! boundary (G3); after that the compiler carries the semantics.

use super::error::SemanticError;
use super::{
    DynAcceleration, DynAngularVelocity, DynForce, DynInertia, DynMoment, DynMomentum,
    DynOrientation, DynPointVelocity, DynPose, DynPosition, DynRigid, DynTwist, DynWrench,
};
use crate::semantics::{
    AccelKind, Acceleration, AngularVelocity, Basis, Body, Force, Frame, Inertia, Moment, Momentum,
    Orientation, Point, PointVelocity, Pose, Position, Real, Rigid, RigidTags, RuleId, Source,
    Term, Twist, Wrench,
};

macro_rules! bridge {
    ($($typed:ident [$($g:ident: $gb:ident),*] => $dynamic:ident;)*) => {$(
        impl<$($g: $gb,)* T: Real> $typed<$($g,)* T> {
            /// Erases the tags to runtime values: the checked twin of this relation.
            #[inline]
            pub fn erase(&self) -> $dynamic<T> {
                $dynamic::assume_from_raw(Self::TAGS, *self.as_coords())
            }
        }

        impl<T: Real> $dynamic<T> {
            /// G3: the typed relation, if this value's tags are exactly the requested ones.
            #[inline]
            pub fn try_typed<$($g: $gb),*>(&self) -> Result<$typed<$($g,)* T>, SemanticError> {
                if self.tags() == <$typed<$($g,)* T>>::TAGS {
                    Ok($typed::assume_from_raw(*self.as_coords()))
                } else {
                    Err(SemanticError::Boundary {
                        rule: RuleId::G3,
                        expected: <$typed<$($g,)* T>>::RELATION,
                        found: self.relation(),
                    })
                }
            }
        }
    )*};
}

/// Terms cross the boundary like the relations they are terms of.
macro_rules! term_bridge {
    ($($typed:ident [$($g:ident: $gb:ident),*] => $dynamic:ident;)*) => {$(
        impl<$($g: $gb,)* T: Real> Term<$typed<$($g,)* T>> {
            /// Erases the tags of the term to runtime values.
            #[inline]
            pub fn erase(&self) -> Term<$dynamic<T>> {
                Term::new(self.relation.erase())
            }
        }

        impl<T: Real> Term<$dynamic<T>> {
            /// G3: the typed term, if its tags are exactly the requested ones.
            #[inline]
            pub fn try_typed<$($g: $gb),*>(&self) -> Result<Term<$typed<$($g,)* T>>, SemanticError> {
                self.relation.try_typed::<$($g),*>().map(Term::new)
            }
        }
    )*};
}

term_bridge! {
    Acceleration [At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind] => DynAcceleration;
    Wrench [At: Point, On: Body, By: Source, In: Basis] => DynWrench;
}

bridge! {
    Position [Of: Point, Wrt: Point, In: Basis] => DynPosition;
    Orientation [Of: Basis, Wrt: Basis] => DynOrientation;
    Pose [Of: Frame, Wrt: Frame] => DynPose;
    Twist [At: Point, Of: Body, Wrt: Body, In: Basis] => DynTwist;
    PointVelocity [At: Point, Of: Body, Wrt: Body, In: Basis] => DynPointVelocity;
    AngularVelocity [Of: Body, Wrt: Body, In: Basis] => DynAngularVelocity;
    Acceleration [At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind] => DynAcceleration;
    Wrench [At: Point, On: Body, By: Source, In: Basis] => DynWrench;
    Moment [At: Point, On: Body, By: Source, In: Basis] => DynMoment;
    Force [On: Body, By: Source, In: Basis] => DynForce;
    Inertia [Of: Body, About: Point, In: Basis] => DynInertia;
    Momentum [At: Point, Of: Body, Wrt: Body, In: Basis] => DynMomentum;
}

impl<A: Body, B: Body> Rigid<A, B> {
    /// Erases the bodies to runtime tags (the typed proof becomes a checked one; the
    /// way back is `DynRigid::try_typed`).
    pub const fn erase(&self) -> DynRigid {
        DynRigid {
            tags: RigidTags {
                a: A::TAG,
                b: B::TAG,
            },
        }
    }
}
