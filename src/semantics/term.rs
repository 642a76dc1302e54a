//! [`Term`]: a contribution to a relation that is not the relation itself.

use core::fmt;

use super::Real;
use super::acceleration::{AccelKind, Acceleration};
use super::coords::{ForceCoords, MotionCoords};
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
/// a net wrench (I1). A term can be superposed onto a relation with identical tags
/// (`a + term`, `a - term`, T7/F1) or onto another term, and nothing else: it cannot be
/// passed where the whole acceleration or wrench is needed (to Newton–Euler, say).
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

/// `R + Term<R>`, `R - Term<R>`, `Term<R> + Term<R>`, with the rule witnesses of R's
/// superposition, and `as_coords` on the term.
macro_rules! term_superposition {
    ($ty:ident, $coords:ident [$($g:ident: $gb:path => $g2:ident: $w:ident),*]) => {
        impl<$($g: $gb,)* T: Real> Term<$ty<$($g,)* T>> {
            /// The raw coordinates of the term.
            #[inline]
            pub const fn as_coords(&self) -> &$coords<T> {
                self.relation.as_coords()
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: Real> core::ops::Add<Term<$ty<$($g2,)* T>>> for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn add(self, term: Term<$ty<$($g2,)* T>>) -> Self {
                Self::assume_from_raw(self.as_coords().add(term.as_coords()))
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: Real> core::ops::Sub<Term<$ty<$($g2,)* T>>> for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn sub(self, term: Term<$ty<$($g2,)* T>>) -> Self {
                Self::assume_from_raw(self.as_coords().sub(term.as_coords()))
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: Real> core::ops::Add<Term<$ty<$($g2,)* T>>>
            for Term<$ty<$($g,)* T>>
        where
            $($g2: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn add(self, term: Term<$ty<$($g2,)* T>>) -> Self {
                Term::new($ty::assume_from_raw(self.as_coords().add(term.as_coords())))
            }
        }
    };
}

term_superposition!(Acceleration, MotionCoords [At: Point => At2: T7Point, Of: Body => Of2: T7Body, Wrt: Body => Wrt2: T7RefBody, In: Basis => In2: T7Basis, K: AccelKind => K2: A3Kind]);
term_superposition!(Wrench, ForceCoords [At: Point => At2: F1Point, On: Body => On2: F1Body, By: Source => By2: F1Source, In: Basis => In2: F1Basis]);
