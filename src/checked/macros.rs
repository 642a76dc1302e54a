//! Impls every checked relation shares, written once.

/// Defines a checked relation: tags record plus raw coordinates.
macro_rules! dyn_relation {
    ($(#[$m:meta])* $name:ident, $tags:ident, $coords:ident, $variant:ident, $neg:ident) => {
        $(#[$m])*
        #[derive(Clone, Copy, PartialEq)]
        pub struct $name<T: $crate::semantics::Real = f64> {
            tags: $tags,
            coords: $coords<T>,
        }

        impl<T: $crate::semantics::Real> $name<T> {
            /// Asserts that `coords` are the coordinates of the relation with `tags`
            /// (escape hatch, as the typed `assume_from_raw`).
            #[inline]
            pub const fn assume_from_raw(tags: $tags, coords: $coords<T>) -> Self {
                $name { tags, coords }
            }

            /// The tags.
            #[inline]
            pub const fn tags(&self) -> $tags {
                self.tags
            }

            /// The raw coordinates.
            #[inline]
            pub const fn as_coords(&self) -> &$coords<T> {
                &self.coords
            }

            /// The tags as a [`Relation`](crate::semantics::Relation), for messages.
            #[inline]
            pub const fn relation(&self) -> $crate::semantics::Relation {
                $crate::semantics::Relation::$variant(self.tags)
            }
        }

        impl<T: $crate::semantics::Real> $crate::checked::error::Describe for $name<T> {
            #[inline]
            fn relation(&self) -> $crate::semantics::Relation {
                $name::relation(self)
            }
        }

        impl<T: $crate::semantics::Real> core::fmt::Debug for $name<T> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{} {:?}", self.relation(), self.coords)
            }
        }

        $crate::checked::macros::dyn_removed!($name);

        // The typed world's refusals (negation, difference, scaling), for the same
        // reasons: each would keep the operand's tags on another relation.
        impl<T: $crate::semantics::Real> core::ops::Neg for $name<T>
        where
            Self: $crate::semantics::refusal::$neg,
        {
            type Output = Self;
            fn neg(self) -> Self {
                self
            }
        }

        impl<R, T: $crate::semantics::Real> core::ops::Sub<R> for $name<T>
        where
            R: $crate::semantics::refusal::T7Difference<Self>,
        {
            type Output = Self;
            fn sub(self, _rhs: R) -> Self {
                self
            }
        }

        impl<K, T: $crate::semantics::Real> core::ops::Mul<K> for $name<T>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn mul(self, _k: K) -> Self {
                self
            }
        }

        impl<T: $crate::semantics::Real> core::ops::Mul<$name<T>> for f64
        where
            $name<T>: $crate::semantics::refusal::T7Scaling<f64>,
        {
            type Output = $name<T>;
            fn mul(self, x: $name<T>) -> $name<T> {
                x
            }
        }

        impl<K, T: $crate::semantics::Real> core::ops::Div<K> for $name<T>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn div(self, _k: K) -> Self {
                self
            }
        }

        impl<K, T: $crate::semantics::Real> core::ops::MulAssign<K> for $name<T>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            fn mul_assign(&mut self, _k: K) {}
        }

        impl<K, T: $crate::semantics::Real> core::ops::DivAssign<K> for $name<T>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            fn div_assign(&mut self, _k: K) {}
        }

        impl<R, T: $crate::semantics::Real> core::ops::SubAssign<R> for $name<T>
        where
            R: $crate::semantics::refusal::T7Difference<Self>,
        {
            fn sub_assign(&mut self, _rhs: R) {}
        }

        // A checked `+` could not refuse without panicking: the checked sum is try_add.
        impl<R, T: $crate::semantics::Real> core::ops::Add<R> for $name<T>
        where
            R: $crate::semantics::refusal::G3CheckedSum<Self>,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }

        impl<R, T: $crate::semantics::Real> core::ops::AddAssign<R> for $name<T>
        where
            R: $crate::semantics::refusal::G3CheckedSum<Self>,
        {
            fn add_assign(&mut self, _rhs: R) {}
        }
    };
}

/// Checked superposition (`try_add`) comparing the listed tag fields with the listed
/// checks (and, for accelerations, the kind, A3; for wrenches, that the source is a
/// contribution, F1). There is no checked `-` and no scaling: as in the typed world
/// they would reach a negation with the operand's tags
/// ([`refusal`](crate::semantics::refusal)).
macro_rules! dyn_superposition {
    ($name:ident { $($check:ident: $($f:ident).+),* $(,)? } $(, kind $kf:ident)? $(, contribution $cf:ident)?) => {
        impl<T: $crate::semantics::Real> $name<T> {
            /// Superposition with a relation of identical tags (the checked `+`).
            #[inline]
            pub fn try_add(&self, rhs: &Self) -> Result<Self, $crate::checked::SemanticError> {
                use $crate::checked::error::{ensure, Op};
                use $crate::semantics::macros::VectorSpace as _;
                use $crate::semantics::rules::checks;
                $(ensure(&checks::$check, Op::Superpose, self.tags.$($f).+, rhs.tags.$($f).+, self, rhs)?;)*
                $($crate::checked::error::ensure_kind(
                    &checks::A3Kind, Op::Superpose, self.tags.$kf, rhs.tags.$kf, rhs)?;)?
                $($crate::checked::error::ensure_contribution(
                    &checks::F1Contribution, Op::Superpose, self.tags.$cf, self, rhs)?;)?
                Ok(Self::assume_from_raw(self.tags, self.coords.vs_add(&rhs.coords)))
            }
        }
    };
}

/// `change_point`, `express_in` and `transform_by` for
/// a checked relation whose tags have one reference point and one basis, with the rule
/// checks of its family (T4/T5 motion, F2/F3 force, I2 inertia).
macro_rules! dyn_point_and_basis_changes {
    (
        $name:ident, $tags:ident { point: $pf:ident, basis: $bf:ident },
        change_point: $cp_doc:literal [$cp_point:ident, $cp_basis:ident],
        express_in: $ex_doc:literal [$ex_basis:ident],
        transform_by: $tr_doc:literal [$tr_point:ident, $tr_basis:ident] $(,)?
    ) => {
        impl<T: $crate::semantics::Real> $name<T> {
            #[doc = $cp_doc]
            #[inline]
            pub fn change_point(
                &self,
                q: &$crate::checked::DynPosition<T>,
            ) -> Result<Self, $crate::checked::SemanticError> {
                use $crate::checked::error::{Op, ensure};
                use $crate::semantics::rules::checks;
                ensure(
                    &checks::$cp_point,
                    Op::ChangePoint,
                    self.tags.$pf,
                    q.tags().wrt,
                    self,
                    q,
                )?;
                ensure(
                    &checks::$cp_basis,
                    Op::ChangePoint,
                    self.tags.$bf,
                    q.tags().basis,
                    self,
                    q,
                )?;
                Ok(self.change_point_kernel(q))
            }

            /// [`change_point`](Self::change_point) without the checks.
            #[inline]
            fn change_point_kernel(&self, q: &$crate::checked::DynPosition<T>) -> Self {
                Self::assume_from_raw(
                    $tags {
                        $pf: q.tags().of,
                        ..self.tags
                    },
                    self.coords.shift(q.as_coords()),
                )
            }

            #[doc = $ex_doc]
            #[inline]
            pub fn express_in(
                &self,
                r: &$crate::checked::DynOrientation<T>,
            ) -> Result<Self, $crate::checked::SemanticError> {
                use $crate::checked::error::{Op, ensure};
                use $crate::semantics::rules::checks;
                ensure(
                    &checks::$ex_basis,
                    Op::ExpressIn,
                    self.tags.$bf,
                    r.tags().of,
                    self,
                    r,
                )?;
                Ok(self.express_in_kernel(r))
            }

            /// [`express_in`](Self::express_in) without the checks.
            #[inline]
            fn express_in_kernel(&self, r: &$crate::checked::DynOrientation<T>) -> Self {
                Self::assume_from_raw(
                    $tags {
                        $bf: r.tags().wrt,
                        ..self.tags
                    },
                    self.coords.rotate(r.as_coords()),
                )
            }

            #[doc = $tr_doc]
            #[inline]
            pub fn transform_by(
                &self,
                x: &$crate::checked::DynPose<T>,
            ) -> Result<Self, $crate::checked::SemanticError> {
                use $crate::checked::error::{Op, ensure};
                use $crate::semantics::rules::checks;
                let src = x.tags().of;
                ensure(
                    &checks::$tr_point,
                    Op::TransformBy,
                    self.tags.$pf,
                    src.origin(),
                    self,
                    x,
                )?;
                ensure(
                    &checks::$tr_basis,
                    Op::TransformBy,
                    self.tags.$bf,
                    src.axes(),
                    self,
                    x,
                )?;
                Ok(self.transform_by_kernel(x))
            }

            /// [`transform_by`](Self::transform_by) without the checks.
            #[inline]
            fn transform_by_kernel(&self, x: &$crate::checked::DynPose<T>) -> Self {
                let dst = x.tags().wrt;
                Self::assume_from_raw(
                    $tags {
                        $pf: dst.origin(),
                        $bf: dst.axes(),
                        ..self.tags
                    },
                    self.coords.transform(x.as_coords()),
                )
            }
        }
    };
}

/// `express_in` for a checked relation stored as one 3-vector (a projection of a twist
/// or a wrench), with the change-of-basis check of its family.
macro_rules! dyn_vector_express_in {
    ($name:ident, $tags:ident, $check:ident, $doc:literal) => {
        impl<T: $crate::semantics::Real> $name<T> {
            #[doc = $doc]
            #[inline]
            pub fn express_in(
                &self,
                r: &$crate::checked::DynOrientation<T>,
            ) -> Result<Self, $crate::checked::SemanticError> {
                use $crate::checked::error::{Op, ensure};
                use $crate::semantics::rules::checks;
                ensure(
                    &checks::$check,
                    Op::ExpressIn,
                    self.tags.basis,
                    r.tags().of,
                    self,
                    r,
                )?;
                Ok(Self::assume_from_raw(
                    $tags {
                        basis: r.tags().wrt,
                        ..self.tags
                    },
                    r.as_coords() * self.coords,
                ))
            }
        }
    };
}

/// The operations the checked twin had and removed, kept so that a call names the rule
/// ([`G2Removed`](crate::semantics::refusal::G2Removed)): the `*_unchecked` forms, and
/// the difference and term superposition of relations.
macro_rules! dyn_removed {
    ($name:ident) => {
        impl<T: $crate::semantics::Real> $name<T> {
            $crate::checked::macros::dyn_removed!(@one $name, Unchecked:
                add_unchecked, sub_unchecked, compose_unchecked, change_point_unchecked,
                change_ref_point_unchecked, express_in_unchecked, transform_by_unchecked,
                cross_motion_unchecked, cross_force_unchecked, dot_unchecked,
                change_orientation_frame_unchecked, change_ref_orientation_frame_unchecked);
            $crate::checked::macros::dyn_removed!(@one $name, TermOrDifference:
                try_sub, try_add_term, try_sub_term);

            /// Removed (G3): the checked `newton_euler` checks its operands.
            #[doc(hidden)]
            pub fn newton_euler_unchecked<A, B>(&self, a: &A, _b: &B) -> Self
            where
                A: $crate::semantics::refusal::G2Removed<$crate::semantics::refusal::removed::Unchecked>,
            {
                $crate::semantics::refusal::G2Removed::refused(a)
            }

            /// Removed (G3): the checked `compose_moving` checks its operands.
            #[doc(hidden)]
            pub fn compose_moving_unchecked<A, B, C>(&self, a: &A, _b: &B, _c: &C) -> Self
            where
                A: $crate::semantics::refusal::G2Removed<$crate::semantics::refusal::removed::Unchecked>,
            {
                $crate::semantics::refusal::G2Removed::refused(a)
            }
        }
    };
    (@one $name:ident, $what:ident: $($method:ident),*) => {$(
        /// Removed: see [`G2Removed`](crate::semantics::refusal::G2Removed).
        #[doc(hidden)]
        pub fn $method<A>(&self, a: &A) -> Self
        where
            A: $crate::semantics::refusal::G2Removed<$crate::semantics::refusal::removed::$what>,
        {
            $crate::semantics::refusal::G2Removed::refused(a)
        }
    )*};
}

pub(crate) use dyn_point_and_basis_changes;
pub(crate) use dyn_relation;
pub(crate) use dyn_removed;
pub(crate) use dyn_superposition;
pub(crate) use dyn_vector_express_in;
