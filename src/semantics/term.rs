//! [`Term`]: a contribution to a relation that is not the relation itself.

use core::fmt;

use super::Real;
use super::acceleration::{AccelKind, Acceleration};
use super::coords::{ForceCoords, MotionCoords};
use super::operand::{AccelerationOperand, Unmatched, WrenchOperand};
use super::refusal::A1TermOperation;
use super::rules::{
    A3Kind, F1Basis, F1Body, F1Point, F1Source, T7Basis, T7Body, T7Point, T7RefBody,
};
use super::tags::{Basis, Body, Point, Source};
use super::wrench::Wrench;

/// A term of relation `R`: a contribution with `R`'s tags that is not an `R` itself.
///
/// The cross products return terms: [`Twist::cross_motion`](super::Twist::cross_motion)
/// gives the coupling term `v_ED × v_DC` of an acceleration `A(C wrt E)` (A1), and
/// [`Twist::cross_force`](super::Twist::cross_force) the gyroscopic term `v ×* (I·v)` of
/// a net wrench (I1). A term superposes only onto another term with identical tags
/// (`term + term`, T7/F1): it is never added to a relation (which would then count it
/// once more, or pass a part for the whole) nor passed where the whole acceleration or
/// wrench is needed (to Newton–Euler, say); the operations that need the coupling and
/// gyroscopic terms ([`compose_moving`](super::Acceleration::compose_moving),
/// [`newton_euler`](super::Inertia::newton_euler)) add them themselves.
///
/// ```
/// use semdyn::semantics::{Acceleration, MotionCoords, Term, Twist, World};
/// use nalgebra::Vector3;
/// semdyn::tags! { point P; body Disc; body Bead; }
/// let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords {
///     angular: Vector3::new(0.0, 0.0, 2.0), linear: Vector3::zeros() });
/// let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords {
///     angular: Vector3::zeros(), linear: Vector3::new(1.0, 0.0, 0.0) });
/// let coupling: Term<Acceleration<P, Bead, World, World>> = v_wd.cross_motion(&v_db);
/// assert_eq!(coupling.as_coords().linear, Vector3::new(0.0, 2.0, 0.0));
/// ```
#[repr(transparent)]
pub struct Term<R> {
    pub(crate) relation: R,
}

impl<R> Term<R> {
    /// Marks `relation` as a term (crate-internal: only the operations that compute a
    /// term make one).
    #[inline]
    pub(crate) const fn new(relation: R) -> Self {
        Term { relation }
    }
}

impl<R: Copy> Clone for Term<R> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}

impl<R: Copy> Copy for Term<R> {}

impl<R: PartialEq> PartialEq for Term<R> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.relation == other.relation
    }
}

impl<R: fmt::Debug> fmt::Debug for Term<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "term of {:?}", self.relation)
    }
}

/// A term as an argument: what a term adds to.
#[diagnostic::on_unimplemented(
    message = "A1/I1: `{Self}` is not a term: a term (the coupling or the gyroscopic term) adds only to a term of the same relation",
    label = "not a Term",
    note = "add terms to terms; the whole acceleration (compose_moving) and the resultant (newton_euler) add their terms themselves"
)]
pub trait TermOperand: sealed::Sealed {
    /// The relation this is a term of.
    type Relation;
    /// The term's relation, holding its coordinates.
    #[doc(hidden)]
    fn term_relation(&self) -> &Self::Relation;
}

mod sealed {
    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not one of semdyn's terms: the term traits are sealed",
        label = "not a term",
        note = "terms come from cross_motion() and cross_force()"
    )]
    pub trait Sealed {}
}

impl<R> sealed::Sealed for Term<R> {}
impl sealed::Sealed for Unmatched {}

impl<R> TermOperand for Term<R> {
    type Relation = R;
    #[inline(always)]
    fn term_relation(&self) -> &R {
        &self.relation
    }
}

#[diagnostic::do_not_recommend]
impl TermOperand for Unmatched {
    type Relation = Unmatched;
    fn term_relation(&self) -> &Unmatched {
        self
    }
}

/// `Term<R> + Term<R>` with the witnesses of R's superposition, and `as_coords`.
macro_rules! term_superposition {
    ($ty:ident: $operand:ident, $coords:ident [$($g:ident: $gb:path => $w:ident),*]) => {
        impl<$($g: $gb,)* T: Real> Term<$ty<$($g,)* T>> {
            /// The raw coordinates of the term.
            #[inline]
            pub const fn as_coords(&self) -> &$coords<T> {
                self.relation.as_coords()
            }
        }

        impl<$($g: $gb,)* X, T: Real> core::ops::Add<X> for Term<$ty<$($g,)* T>>
        where
            X: TermOperand,
            X::Relation: $operand<Scalar = T>,
            $(<X::Relation as $operand>::$g: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn add(self, term: X) -> Self {
                Term::new($ty::assume_from_raw(
                    self.as_coords().add(term.term_relation().operand_coords()),
                ))
            }
        }

        impl<$($g: $gb,)* X, T: Real> core::ops::AddAssign<X> for Term<$ty<$($g,)* T>>
        where
            X: TermOperand,
            X::Relation: $operand<Scalar = T>,
            $(<X::Relation as $operand>::$g: $w<$g>,)*
        {
            #[inline]
            fn add_assign(&mut self, term: X) {
                *self = Term::new($ty::assume_from_raw(
                    self.as_coords().add(term.term_relation().operand_coords()),
                ));
            }
        }
    };
}

term_superposition!(Acceleration: AccelerationOperand, MotionCoords [At: Point => T7Point, Of: Body => T7Body, Wrt: Body => T7RefBody, In: Basis => T7Basis, K: AccelKind => A3Kind]);
term_superposition!(Wrench: WrenchOperand, ForceCoords [At: Point => F1Point, On: Body => F1Body, By: Source => F1Source, In: Basis => F1Basis]);

impl<R: Copy, X> core::iter::Sum<X> for Term<R>
where
    Term<R>: core::ops::Add<X, Output = Term<R>>,
    R: TermZero,
{
    /// The sum of terms (no term is a zero term, which adds nothing to a term).
    fn sum<I: Iterator<Item = X>>(iter: I) -> Self {
        iter.fold(Term::new(R::zero_coords()), |acc, t| acc + t)
    }
}

/// The zero term of a relation (crate-internal: for `Sum` of terms).
pub trait TermZero: Sized + sealed::Sealed {
    /// The relation with zero coordinates, to be wrapped in a term.
    #[doc(hidden)]
    fn zero_coords() -> Self;
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind, T: Real> sealed::Sealed
    for Acceleration<At, Of, Wrt, In, K, T>
{
}
impl<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind, T: Real> TermZero
    for Acceleration<At, Of, Wrt, In, K, T>
{
    fn zero_coords() -> Self {
        Acceleration::assume_from_raw(MotionCoords::zero())
    }
}
impl<At: Point, On: Body, By: Source, In: Basis, T: Real> sealed::Sealed
    for Wrench<At, On, By, In, T>
{
}
impl<At: Point, On: Body, By: Source, In: Basis, T: Real> TermZero for Wrench<At, On, By, In, T> {
    fn zero_coords() -> Self {
        Wrench::assume_from_raw(ForceCoords::zero())
    }
}

/// The operations of a relation, refused on a term of it (A1, I1): a term is a part of
/// the relation, not the relation.
macro_rules! term_refusals {
    ($($method:ident),*) => {
        impl<R> Term<R> {
            $(
                /// Refused (A1, I1): a term is not the relation.
                #[doc(hidden)]
                pub fn $method<A>(&self, _a: &A) -> Self
                where
                    A: A1TermOperation<Self>,
                    R: Copy,
                {
                    *self
                }
            )*
        }
    };
}

impl<R: Copy> Term<R> {
    /// Refused (A1, I1): a term is not the relation; it has no inverse.
    #[doc(hidden)]
    pub fn inverse(&self) -> Self
    where
        Self: A1TermOperation<Self>,
    {
        *self
    }

    /// Refused (A1, I1): a term is not a wrench exerted by a body; it has no reaction.
    #[doc(hidden)]
    pub fn reaction(&self) -> Self
    where
        Self: A1TermOperation<Self>,
    {
        *self
    }

    /// Refused (A1, I1): a term is not a contribution to a partial sum.
    #[doc(hidden)]
    pub fn into_partial(&self) -> Self
    where
        Self: A1TermOperation<Self>,
    {
        *self
    }
}

term_refusals!(
    to_classical,
    to_spatial,
    change_point,
    change_point_with,
    express_in,
    transform_by,
    transform_by_inverse,
    compose,
    rebase_rigid,
    rebody_rigid,
    dot,
    power
);

super::refusal::refuse_wrapper_ops!(Term);
