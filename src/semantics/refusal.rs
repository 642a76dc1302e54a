//! Operations that have no meaning, refused with the rule that says why.
//!
//! A relation offers only the operations its rules allow; a plausible mistake that is
//! not one of them (`-v`, `a - b`, `2.0 * v`, an empty `Sum`, adding two positions,
//! composing accelerations like twists) is implemented with a bound that never holds,
//! so that the compiler refuses it with the rule and the fix instead of "no method" or
//! "cannot apply unary operator". The traits below are those bounds: sealed, and
//! implemented for nothing.

mod sealed {
    /// Implemented for nothing: no refusal can be lifted from outside.
    pub trait Never {}
}

/// `-x`: negating a relation changes what it is about (T1, P1, O1, V1, W1, F5).
#[diagnostic::on_unimplemented(
    message = "T1/P1/F5: `{Self}` has no unary minus: negating a relation changes what it is about",
    label = "no unary minus",
    note = "-V(Of wrt Wrt) is V(Wrt wrt Of), another relation: use inverse(); the equal and opposite wrench is reaction()"
)]
pub trait Negation: sealed::Never {}

/// `a - b`: a difference of two relations is not that relation (T7, F1, I2).
#[diagnostic::on_unimplemented(
    message = "T7/F1/I2: `{Self}` has no `-`: the difference of two relations is not that relation, and `zero - x` would be x negated with x's tags",
    label = "no difference of relations",
    note = "compare coordinates outside the types (a.as_coords().sub(b.as_coords())); reverse a relation with inverse(), take a reaction with reaction()"
)]
pub trait Difference: sealed::Never {}

/// `k * x`, `x / k`: a scaled relation is not that relation (T7, F1, I2).
#[diagnostic::on_unimplemented(
    message = "T7/F1/I2: `{Self}` cannot be scaled: k·x keeps x's tags but is not x (and k = -1 is a negation in disguise)",
    label = "no scaling of a relation",
    note = "a joint's MotionSubspace times its rate is the joint's twist; scale coordinates outside the types (as_coords())"
)]
pub trait Scaling: sealed::Never {}

/// `iter.sum()`: an empty sum would be a zero relation with any tags (T7, I2).
#[diagnostic::on_unimplemented(
    message = "T7/I2: `{Self}` has no Sum: an empty sum would be a zero `{Self}`, a claim about its bodies that nothing checks",
    label = "no Sum",
    note = "fold with reduce() and handle the empty case; wrenches exerted by a body, and partial sums, do sum (zero is no push)"
)]
pub trait EmptySum: sealed::Never {
    /// Never called: the trait has no implementation.
    #[doc(hidden)]
    fn empty() -> Self
    where
        Self: Sized;
}

/// `p + q` on positions, orientations and poses: they chain, they do not add (P2, O2,
/// X2).
#[diagnostic::on_unimplemented(
    message = "P2/O2/X2: `{Self}` does not add: positions, orientations and poses chain with compose()",
    label = "chained with compose(), not added",
    note = "p_AB.compose(&p_BC) = p_AC, R_AB * R_BC = R_AC, X_AB * X_BC = X_AC (matrix order, P4)"
)]
pub trait Chained: sealed::Never {}

/// `a.compose(&b)` on accelerations: the coupling term is missing (A1).
#[diagnostic::on_unimplemented(
    message = "A1: accelerations do not compose like twists: A(C wrt E) = A(D wrt E) + A(C wrt D) + V(D wrt E) × V(C wrt D)",
    label = "no plain composition",
    note = "a_ED.compose_moving(&v_ED, &a_DC, &v_DC) adds the coupling term; the term alone is v_ED.cross_motion(&v_DC)"
)]
pub trait AccelerationComposition: sealed::Never {}

/// `w.inverse()` on a wrench: the opposite wrench is the reaction (F5).
#[diagnostic::on_unimplemented(
    message = "F5: a wrench has no inverse: the equal and opposite wrench is exerted by the other body, reaction()",
    label = "no inverse",
    note = "w.reaction() turns Wrench(on B by A) into Wrench(on A by B); a resultant (by Net) has none"
)]
pub trait WrenchInverse: sealed::Never {}

/// `w.compose(&v)` on wrenches: wrenches on one body superpose (F1).
#[diagnostic::on_unimplemented(
    message = "F1: wrenches do not compose: wrenches acting on one body, at one point, in one basis superpose with +",
    label = "no composition of wrenches",
    note = "move wrenches to one point (change_point, transform_by) and add them; collect several sources with into_partial()"
)]
pub trait WrenchComposition: sealed::Never {}

/// Implements the refused vector-space operators (`-x`, `a - b`, `a -= b`, `k * x`,
/// `x * k`, `x / k`, `Sum`) on a relation type, each with its refusal bound.
macro_rules! refuse_vector_ops {
    ($ty:ident $gens:tt $(, $extra:ident)*) => {
        $crate::semantics::refusal::refuse_vector_ops!(@base $ty $gens);
        $($crate::semantics::refusal::refuse_vector_ops!(@$extra $ty $gens);)*
    };
    (@base $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* T: $crate::semantics::Real> core::ops::Neg for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Negation,
        {
            type Output = Self;
            fn neg(self) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Sub<R> for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Difference,
        {
            type Output = Self;
            fn sub(self, _rhs: R) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::SubAssign<R> for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Difference,
        {
            fn sub_assign(&mut self, _rhs: R) {}
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> core::ops::Div<T> for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Scaling,
        {
            type Output = Self;
            fn div(self, _k: T) -> Self {
                self
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f64>> for f64
        where
            $ty<$($g,)* f64>: $crate::semantics::refusal::Scaling,
        {
            type Output = $ty<$($g,)* f64>;
            fn mul(self, x: $ty<$($g,)* f64>) -> $ty<$($g,)* f64> {
                x
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f32>> for f32
        where
            $ty<$($g,)* f32>: $crate::semantics::refusal::Scaling,
        {
            type Output = $ty<$($g,)* f32>;
            fn mul(self, x: $ty<$($g,)* f32>) -> $ty<$($g,)* f32> {
                x
            }
        }
    };
    (@scale $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* T: $crate::semantics::Real> core::ops::Mul<T> for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Scaling,
        {
            type Output = Self;
            fn mul(self, _k: T) -> Self {
                self
            }
        }
    };
    (@sum $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* T: $crate::semantics::Real> core::iter::Sum for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::EmptySum,
        {
            fn sum<I: Iterator<Item = Self>>(_iter: I) -> Self {
                <Self as $crate::semantics::refusal::EmptySum>::empty()
            }
        }
    };
    (@add $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::Chained,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }
    };
}

pub(crate) use refuse_vector_ops;
