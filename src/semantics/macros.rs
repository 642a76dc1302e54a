//! Impls every typed relation shares, written once.
//!
//! Clone/Copy/PartialEq/Debug are written by hand (not derived) so that no bound falls
//! on the marker types.

use nalgebra::Vector3;

use super::coords::{ForceCoords, InertiaCoords, MotionCoords, Real};

/// The vector-space sum superposition needs, on every coordinate kind.
pub(crate) trait VectorSpace<T: Real>: Copy {
    fn vs_add(&self, o: &Self) -> Self;
}

macro_rules! vector_space_by_methods {
    ($($c:ident),*) => {$(
        impl<T: Real> VectorSpace<T> for $c<T> {
            #[inline]
            fn vs_add(&self, o: &Self) -> Self {
                self.add(o)
            }
        }
    )*};
}

vector_space_by_methods!(MotionCoords, ForceCoords, InertiaCoords);

impl<T: Real> VectorSpace<T> for Vector3<T> {
    #[inline]
    fn vs_add(&self, o: &Self) -> Self {
        self + o
    }
}

/// Defines a typed relation struct and its shared impls.
///
/// `relation!(Twist [At: Point, Of: Body, Wrt: Body, In: Basis] MotionCoords,
///  Twist(MotionTags { at: At::TAG, … }))`.
macro_rules! relation {
    (
        $(#[$m:meta])*
        $ty:ident [$($g:ident: $gb:path),* $(; $k:ident: $kb:path = $kd:ty)?] $coords:ident,
        $variant:ident($tags_ty:ident { $($field:ident: $val:expr),* $(,)? })
    ) => {
        $(#[$m])*
        #[repr(transparent)]
        pub struct $ty<$($g: $gb,)* $($k: $kb = $kd,)? T: $crate::semantics::Real = f64> {
            coords: $coords<T>,
            _tags: core::marker::PhantomData<fn() -> ($($g,)* $($k,)?)>,
        }

        impl<$($g: $gb,)* $($k: $kb,)? T: $crate::semantics::Real> $ty<$($g,)* $($k,)? T> {
            /// This relation's tags as runtime values (what `erase()` attaches).
            pub const TAGS: $tags_ty = $tags_ty { $($field: $val),* };

            /// The tags, as a [`Relation`](crate::semantics::Relation) for messages.
            pub const RELATION: $crate::semantics::Relation =
                $crate::semantics::Relation::$variant(Self::TAGS);

            /// The raw coordinates (escape hatch; the tags stay behind).
            #[inline]
            pub const fn as_coords(&self) -> &$coords<T> {
                &self.coords
            }

            /// The raw coordinates, by value.
            #[inline]
            pub const fn into_coords(self) -> $coords<T> {
                self.coords
            }

            /// Asserts that `coords` are the coordinates of this relation (escape hatch).
            ///
            /// Named for what it claims: nothing checks that the numbers mean what the
            /// type says. Prefer deriving relations from others with the operations.
            #[inline]
            pub const fn assume_from_raw(coords: $coords<T>) -> Self {
                $ty {
                    coords,
                    _tags: core::marker::PhantomData,
                }
            }
        }

        impl<$($g: $gb,)* $($k: $kb,)? T: $crate::semantics::Real> Clone for $ty<$($g,)* $($k,)? T> {
            #[inline]
            fn clone(&self) -> Self {
                *self
            }
        }

        impl<$($g: $gb,)* $($k: $kb,)? T: $crate::semantics::Real> Copy for $ty<$($g,)* $($k,)? T> {}

        impl<$($g: $gb,)* $($k: $kb,)? T: $crate::semantics::Real> PartialEq for $ty<$($g,)* $($k,)? T> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.coords == other.coords
            }
        }

        impl<$($g: $gb,)* $($k: $kb,)? T: $crate::semantics::Real> core::fmt::Debug for $ty<$($g,)* $($k,)? T> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{} {:?}", Self::RELATION, self.coords)
            }
        }
    };
}

/// Superposition (`+`, `+=`) between relations with identical tags, each tag compared
/// by a rule witness so that a mismatch names the rule; the right operand is any
/// `$operand` (another kind, or a [`Term`](crate::semantics::Term), is refused by the
/// operand trait, naming its rule). The vector-space operations that would reach a
/// negation or a mislabelled scale (`-`, `-x`, `k·x`, an empty `Sum`) are refused
/// ([`refusal`](crate::semantics::refusal)). `where` adds bounds on the left operand's
/// tags (a wrench's source must be a contribution, F1).
macro_rules! superposition {
    ($ty:ident: $operand:ident [$($g:ident: $gb:path => $w:ident),*] $(where $($bound:tt)*)?) => {
        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::operand::$operand<Scalar = T>,
            $(R::$g: $w<$g>,)*
            $($($bound)*,)?
            R: $crate::semantics::macros::Superposes<Self>,
        {
            // A projection, not `Self`: it normalises only for identical tags, so a sum
            // written with a type annotation is refused by the rule, not by the
            // annotation.
            type Output = <R as $crate::semantics::macros::Superposes<Self>>::Output;
            #[inline]
            fn add(self, rhs: R) -> Self::Output {
                rhs.superposed_on(&self)
            }
        }

        impl<'a, $($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for &'a $ty<$($g,)* T>
        where
            R: $crate::semantics::operand::$operand<Scalar = T>,
            $(R::$g: $w<$g>,)*
            $($($bound)*,)?
            R: $crate::semantics::macros::Superposes<$ty<$($g,)* T>>,
        {
            type Output = <R as $crate::semantics::macros::Superposes<$ty<$($g,)* T>>>::Output;
            #[inline]
            fn add(self, rhs: R) -> Self::Output {
                rhs.superposed_on(self)
            }
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> $crate::semantics::macros::Superposes<$ty<$($g,)* T>>
            for $ty<$($g,)* T>
        {
            type Output = Self;
            #[inline(always)]
            fn superposed_on(&self, left: &Self) -> Self {
                use $crate::semantics::macros::VectorSpace as _;
                Self::assume_from_raw(left.coords.vs_add(&self.coords))
            }
        }

        impl<'a, $($g: $gb,)* T: $crate::semantics::Real> $crate::semantics::macros::Superposes<$ty<$($g,)* T>>
            for &'a $ty<$($g,)* T>
        {
            type Output = $ty<$($g,)* T>;
            #[inline(always)]
            fn superposed_on(&self, left: &$ty<$($g,)* T>) -> $ty<$($g,)* T> {
                (**self).superposed_on(left)
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::AddAssign<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::operand::$operand<Scalar = T>,
            $(R::$g: $w<$g>,)*
            $($($bound)*)?
        {
            #[inline]
            fn add_assign(&mut self, rhs: R) {
                use $crate::semantics::macros::VectorSpace as _;
                self.coords = self.coords.vs_add(rhs.operand_coords());
            }
        }
    };
}

/// Superposition's result: `L + Self` for identical tags (the one implementation per
/// relation; the witnesses on `+` name the tag that differs).
#[doc(hidden)]
#[diagnostic::on_unimplemented(
    message = "T7/F1/I2: `{L}` + `{Self}`: superposition adds only relations with identical tags",
    label = "not the same relation",
    note = "`+` adds contributions with identical tags; chaining is compose(), moving to one point change_point()"
)]
pub trait Superposes<L> {
    /// The sum's type: `L`.
    type Output;
    /// `left + self`.
    fn superposed_on(&self, left: &L) -> Self::Output;
}

#[diagnostic::do_not_recommend]
impl<L> Superposes<L> for crate::semantics::rules::Unmatched {
    type Output = crate::semantics::rules::Unmatched;
    fn superposed_on(&self, _left: &L) -> Self::Output {
        match *self {}
    }
}

/// The change of basis and the Plücker transforms of a spatial relation
/// `$ty<At, _, _, In>` (its point first, its basis last: twist, motion subspace,
/// wrench), each tag compared by the rule's witnesses (`$point`, `$basis`: T5 for
/// motion, F3 for force). The coordinate kind brings the arithmetic (`rotate`,
/// `transform`, `transform_inverse`); the doc comments are the caller's.
macro_rules! frame_changes {
    (
        $ty:ident [$m1:ident: $mb1:path, $m2:ident: $mb2:path] $point:ident, $basis:ident;
        $(#[$express:meta])* express_in;
        $(#[$transform:meta])* transform_by;
        $(#[$inverse:meta])* transform_by_inverse;
    ) => {
        impl<At: Point, $m1: $mb1, $m2: $mb2, In: Basis, T: Real> $ty<At, $m1, $m2, In, T> {
            $(#[$express])*
            #[inline]
            pub fn express_in<R>(&self, r: &R) -> $ty<At, $m1, $m2, R::Wrt, T>
            where
                R: OrientationOperand<Scalar = T>,
                R::Of: $basis<In>,
            {
                $ty::assume_from_raw(self.coords.rotate(r.operand_coords()))
            }

            $(#[$transform])*
            #[inline]
            pub fn transform_by<X>(
                &self,
                x: &X,
            ) -> $ty<<X::Wrt as Frame>::Origin, $m1, $m2, <X::Wrt as Frame>::Axes, T>
            where
                X: PoseOperand<Scalar = T>,
                <X::Of as Frame>::Origin: $point<At>,
                <X::Of as Frame>::Axes: $basis<In>,
            {
                $ty::assume_from_raw(self.coords.transform(x.operand_coords()))
            }

            $(#[$inverse])*
            #[inline]
            pub fn transform_by_inverse<X>(
                &self,
                x: &X,
            ) -> $ty<<X::Of as Frame>::Origin, $m1, $m2, <X::Of as Frame>::Axes, T>
            where
                X: PoseOperand<Scalar = T>,
                <X::Wrt as Frame>::Origin: $point<At>,
                <X::Wrt as Frame>::Axes: $basis<In>,
            {
                $ty::assume_from_raw(self.coords.transform_inverse(x.operand_coords()))
            }
        }
    };
}

pub(crate) use frame_changes;
pub(crate) use relation;
pub(crate) use superposition;
