//! Impls every typed relation shares, written once.
//!
//! Clone/Copy/PartialEq/Debug are written by hand (not derived) so that no bound falls
//! on the marker types.

use nalgebra::Vector3;

use super::coords::{ForceCoords, InertiaCoords, MotionCoords, Real};

/// The vector-space operations superposition needs, on every coordinate kind.
pub(crate) trait VectorSpace<T: Real>: Copy {
    fn vs_add(&self, o: &Self) -> Self;
    fn vs_sub(&self, o: &Self) -> Self;
    fn vs_scale(&self, k: T) -> Self;
    fn vs_zero() -> Self;
}

macro_rules! vector_space_by_methods {
    ($($c:ident),*) => {$(
        impl<T: Real> VectorSpace<T> for $c<T> {
            #[inline]
            fn vs_add(&self, o: &Self) -> Self {
                self.add(o)
            }
            #[inline]
            fn vs_sub(&self, o: &Self) -> Self {
                self.sub(o)
            }
            #[inline]
            fn vs_scale(&self, k: T) -> Self {
                self.scale(k)
            }
            #[inline]
            fn vs_zero() -> Self {
                Self::zero()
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
    #[inline]
    fn vs_sub(&self, o: &Self) -> Self {
        self - o
    }
    #[inline]
    fn vs_scale(&self, k: T) -> Self {
        self * k
    }
    #[inline]
    fn vs_zero() -> Self {
        Vector3::zeros()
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

/// Superposition (`+`, `-`, `+=`, `-=`, `Sum`) between relations with identical tags,
/// each tag compared by a rule witness so that a mismatch names the rule, and scalar
/// multiplication (which keeps the tags).
macro_rules! superposition {
    ($ty:ident [$($g:ident: $gb:path => $g2:ident: $w:ident),*]) => {
        impl<$($g: $gb, $g2: $gb,)* T: $crate::semantics::Real> core::ops::Add<$ty<$($g2,)* T>>
            for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn add(self, rhs: $ty<$($g2,)* T>) -> Self {
                use $crate::semantics::macros::VectorSpace as _;
                Self::assume_from_raw(self.coords.vs_add(&rhs.coords))
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: $crate::semantics::Real> core::ops::Sub<$ty<$($g2,)* T>>
            for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: $ty<$($g2,)* T>) -> Self {
                use $crate::semantics::macros::VectorSpace as _;
                Self::assume_from_raw(self.coords.vs_sub(&rhs.coords))
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: $crate::semantics::Real> core::ops::AddAssign<$ty<$($g2,)* T>>
            for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            #[inline]
            fn add_assign(&mut self, rhs: $ty<$($g2,)* T>) {
                use $crate::semantics::macros::VectorSpace as _;
                self.coords = self.coords.vs_add(&rhs.coords);
            }
        }

        impl<$($g: $gb, $g2: $gb,)* T: $crate::semantics::Real> core::ops::SubAssign<$ty<$($g2,)* T>>
            for $ty<$($g,)* T>
        where
            $($g2: $w<$g>,)*
        {
            #[inline]
            fn sub_assign(&mut self, rhs: $ty<$($g2,)* T>) {
                use $crate::semantics::macros::VectorSpace as _;
                self.coords = self.coords.vs_sub(&rhs.coords);
            }
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> core::ops::Mul<T> for $ty<$($g,)* T> {
            type Output = Self;
            #[inline]
            fn mul(self, k: T) -> Self {
                use $crate::semantics::macros::VectorSpace as _;
                Self::assume_from_raw(self.coords.vs_scale(k))
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f64>> for f64 {
            type Output = $ty<$($g,)* f64>;
            #[inline]
            fn mul(self, x: $ty<$($g,)* f64>) -> $ty<$($g,)* f64> {
                x * self
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f32>> for f32 {
            type Output = $ty<$($g,)* f32>;
            #[inline]
            fn mul(self, x: $ty<$($g,)* f32>) -> $ty<$($g,)* f32> {
                x * self
            }
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> core::iter::Sum for $ty<$($g,)* T> {
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                use $crate::semantics::macros::VectorSpace as _;
                let mut iter = iter;
                match iter.next() {
                    Some(first) => iter.fold(first, |acc, x| {
                        Self::assume_from_raw(acc.coords.vs_add(&x.coords))
                    }),
                    None => Self::assume_from_raw($crate::semantics::macros::VectorSpace::vs_zero()),
                }
            }
        }
    };
}

pub(crate) use relation;
pub(crate) use superposition;
