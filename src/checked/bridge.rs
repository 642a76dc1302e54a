//! The bridges between the typed and the checked worlds: `erase()` and `try_typed()`.
//!
//! `erase()` attaches the markers' runtime tags (their `const TAG`s) and cannot fail.
//! `try_typed::<…>()` compares the value's tags with the requested type's once, at the
//! boundary (G3); after that the compiler carries the semantics. It also keeps one
//! marker type per runtime name (G4): the first marker type to cross with a name owns
//! it (`"world"` is [`World`](crate::semantics::World)'s from the start), and a value erased from one marker
//! type never types as another of the same name.

use super::error::SemanticError;
use super::{
    DynAcceleration, DynAngularVelocity, DynForce, DynInertia, DynMoment, DynMomentum,
    DynOrientation, DynPointVelocity, DynPose, DynPosition, DynRigid, DynTwist, DynWrench,
};
use crate::semantics::tags::owners;
use crate::semantics::{
    AccelKind, Acceleration, AngularVelocity, Basis, Body, Force, Frame, Inertia, Marker,
    MarkerType, Moment, Momentum, Orientation, Point, PointVelocity, Pose, Position, Real,
    Relation, Rigid, RigidTags, RuleId, Source, TagKind, Term, Twist, Wrench,
};

/// G4: claims `name` of `kind` for marker `M`, or names the marker type that owns it.
fn claim<M: Marker>(kind: TagKind) -> Result<(), SemanticError> {
    let requested = MarkerType::of::<M>();
    owners::claim(kind, M::NAME, requested).map_err(|owner| SemanticError::NameTaken {
        rule: RuleId::G4,
        kind,
        name: M::NAME,
        owner: owner.type_name(),
        requested: requested.type_name(),
    })
}

/// A claim for each marker parameter of a typed relation, by its kind.
trait Claim {
    fn claim() -> Result<(), SemanticError>;
}

macro_rules! kind_claims {
    ($($kind:ident => $marker:ident;)*) => {$(
        struct $marker<M>(core::marker::PhantomData<M>);
        impl<M: $kind> Claim for $marker<M> {
            fn claim() -> Result<(), SemanticError> {
                claim::<M>(TagKind::$kind)
            }
        }
    )*};
}

kind_claims! {
    Point => PointClaim;
    Basis => BasisClaim;
    Body => BodyClaim;
    Frame => FrameClaim;
}

/// A frame's parts cross with it.
struct FrameParts<F>(core::marker::PhantomData<F>);
impl<F: Frame> Claim for FrameParts<F> {
    fn claim() -> Result<(), SemanticError> {
        FrameClaim::<F>::claim()?;
        PointClaim::<F::Origin>::claim()?;
        BasisClaim::<F::Axes>::claim()?;
        BodyClaim::<F::Body>::claim()
    }
}

/// A source that is a body crosses as one; `Net` and `Partial` are semdyn's own.
struct SourceClaim<S>(core::marker::PhantomData<S>);
impl<S: Source> Claim for SourceClaim<S> {
    fn claim() -> Result<(), SemanticError> {
        match S::SOURCE.as_body() {
            Some(_) => claim::<S>(TagKind::Body),
            None => Ok(()),
        }
    }
}

/// An acceleration kind is no tag.
struct NoClaim<K>(core::marker::PhantomData<K>);
impl<K> Claim for NoClaim<K> {
    fn claim() -> Result<(), SemanticError> {
        Ok(())
    }
}

macro_rules! claim_of {
    (Point, $g:ident) => {
        PointClaim::<$g>
    };
    (Basis, $g:ident) => {
        BasisClaim::<$g>
    };
    (Body, $g:ident) => {
        BodyClaim::<$g>
    };
    (Frame, $g:ident) => {
        FrameParts::<$g>
    };
    (Source, $g:ident) => {
        SourceClaim::<$g>
    };
    (AccelKind, $g:ident) => {
        NoClaim::<$g>
    };
}

/// G3 with the G4 diagnosis: when a requested tag and the value's have one name but
/// come from two marker types, the refusal names both types.
fn boundary_error(expected: Relation, found: Relation) -> SemanticError {
    for (e, f) in expected.tags().into_iter().zip(found.tags()) {
        if let (Some(want), Some(have)) = (e.marker(), f.marker())
            && e.id() == f.id()
            && want != have
        {
            return SemanticError::NameTaken {
                rule: RuleId::G4,
                kind: e.kind(),
                name: e.name(),
                owner: have.type_name(),
                requested: want.type_name(),
            };
        }
    }
    SemanticError::Boundary {
        rule: RuleId::G3,
        expected,
        found,
    }
}

macro_rules! bridge {
    ($($typed:ident [$($g:ident: $gb:ident),*] => $dynamic:ident;)*) => {$(
        impl<$($g: $gb,)* T: Real> $typed<$($g,)* T> {
            /// Erases the tags to runtime values: the checked twin of this relation.
            #[inline]
            pub fn erase(&self) -> $dynamic<T> {
                // The markers claim their names (G4): a name another marker type owns
                // stays that type's, and this value's tags then match no runtime tag
                // of it.
                $(let _ = <claim_of!($gb, $g) as Claim>::claim();)*
                $dynamic::assume_from_raw(Self::TAGS, *self.as_coords())
            }
        }

        impl<T: Real> $dynamic<T> {
            /// G3: the typed relation, if this value's tags are exactly the requested
            /// ones; G4: refused if a requested marker's runtime name belongs to
            /// another marker type.
            #[inline]
            pub fn try_typed<$($g: $gb),*>(&self) -> Result<$typed<$($g,)* T>, SemanticError> {
                $(<claim_of!($gb, $g) as Claim>::claim()?;)*
                if self.tags() == <$typed<$($g,)* T>>::TAGS {
                    Ok($typed::assume_from_raw(*self.as_coords()))
                } else {
                    Err(boundary_error(<$typed<$($g,)* T>>::RELATION, self.relation()))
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

impl DynRigid {
    /// G3: the typed proof, if the bodies are `A` and `B` (G4: and their names are
    /// theirs).
    ///
    /// A proof of one body to itself (`a == b`) only types as `Rigid<A, A>`: two marker
    /// types that share a runtime name are not thereby rigidly attached.
    pub fn try_typed<A: Body, B: Body>(&self) -> Result<Rigid<A, B>, SemanticError> {
        BodyClaim::<A>::claim()?;
        BodyClaim::<B>::claim()?;
        let expected = RigidTags {
            a: A::TAG,
            b: B::TAG,
        };
        let aliased = self.tags.a == self.tags.b
            && core::any::TypeId::of::<A>() != core::any::TypeId::of::<B>();
        if self.tags == expected && !aliased {
            Ok(self.retyped())
        } else {
            Err(boundary_error(
                Relation::Rigid(expected),
                Relation::Rigid(self.tags),
            ))
        }
    }
}
