//! Operations that have no meaning, refused with the rule that says why.
//!
//! A relation offers only the operations its rules allow; a plausible mistake that is
//! not one of them (`-v`, `a - b`, `2.0 * v`, an empty `Sum`, adding two positions,
//! composing accelerations like twists, the inverse of a wrench) is implemented with a
//! bound that never holds, so that the compiler refuses it naming the rule (in its
//! message, or, for `-x` and methods without arguments, in the name of the bound it
//! reports: `T1Negation`, `F5Inverse`) instead of "no method" or "cannot apply unary
//! operator". The traits below are those bounds: sealed, and implemented for nothing.
//! Where the bound can be put on the right operand, the compiler shows its message.

mod sealed {
    /// Implemented for nothing: no refusal can be lifted from outside.
    pub trait Never {}
}

macro_rules! negations {
    ($($(#[$m:meta])* $name:ident: $message:literal, $fix:literal;)*) => {$(
        $(#[$m])*
        #[diagnostic::on_unimplemented(message = $message, label = "no unary minus", note = $fix)]
        pub trait $name: sealed::Never {}
    )*};
}

negations! {
    /// `-x` on a motion vector: `-V(Of wrt Wrt)` is `V(Wrt wrt Of)`, another relation (T1,
    /// V1, W1).
    T1Negation: "T1: `{Self}` has no unary minus: negating a motion vector changes what it is about",
        "-V(Of wrt Wrt) is V(Wrt wrt Of): use inverse(), which changes the type";
    /// `-p` on a position: `-p(Of, Wrt)` is `p(Wrt, Of)` (P1).
    P1Negation: "P1: `{Self}` has no unary minus: negating a position changes what it is about",
        "-p(Of, Wrt) is p(Wrt, Of): use inverse(), which changes the type";
    /// `-R` on an orientation (O1).
    O1Negation: "O1: `{Self}` has no unary minus",
        "the orientation of Wrt relative to Of is inverse()";
    /// `-X` on a pose (X2).
    X2Negation: "X2: `{Self}` has no unary minus",
        "the pose of Wrt relative to Of is inverse()";
    /// `-w` on a force vector: the opposite wrench is exerted by the other body (F5).
    F5Negation: "F5: `{Self}` has no unary minus: negating a wrench changes who exerts it",
        "the equal and opposite wrench is reaction() (exerted by the other body); a resultant has none";
    /// `-I` on an inertia (I2).
    I2Negation: "I2: `{Self}` has no unary minus",
        "an inertia has no negative: inertias add only as parts of one body";
    /// `-g` on gravity: `−g` is the fixed base's acceleration, made once (A1).
    A1GravityNegation: "A1: `{Self}` has no unary minus: `-g` is the acceleration of the fixed base relative to a free-falling frame",
        "gravity_as_base_acceleration(&g, &fixed) makes it, with the proof that the base is fixed to the world";
}

/// `a - b`: a difference of two relations is not that relation (T7, F1, I2). The bound
/// is on the right operand `Self`, `L` is the left operand.
#[diagnostic::on_unimplemented(
    message = "T7/F1/I2: no `-` between relations (`{L}` - `{Self}`): the difference of two relations is not that relation, and `zero - x` would be x negated with x's tags",
    label = "no difference of relations",
    note = "compare coordinates outside the types (a.as_coords().sub(b.as_coords())); reverse a relation with inverse(), take a reaction with reaction()"
)]
pub trait T7Difference<L>: sealed::Never {}

/// `k * x`, `x * k`, `x / k`: a scaled relation is not that relation (T7, F1, I2). One
/// operand is `Self`, the other `X`.
#[diagnostic::on_unimplemented(
    message = "T7/F1/I2: a relation cannot be scaled (`{Self}` with `{X}`): k·x keeps x's tags but is not x, and k = -1 is a negation in disguise",
    label = "no scaling of a relation",
    note = "a joint's MotionSubspace times its rate is the joint's twist; scale coordinates outside the types (as_coords())"
)]
pub trait T7Scaling<X>: sealed::Never {}

/// `iter.sum()`: an empty sum would be a zero relation with any tags (T7, I2). The bound
/// is on the items `Self`; `S` is the sum.
#[diagnostic::on_unimplemented(
    message = "T7/I2: `{S}` has no Sum: an empty sum would be a zero `{S}`, a claim about its bodies that nothing checks",
    label = "no Sum",
    note = "fold with reduce() and handle the empty case; wrenches exerted by a body, and partial sums, do sum (zero is no push)"
)]
pub trait T7EmptySum<S>: sealed::Never {
    /// Never called: the trait has no implementation.
    #[doc(hidden)]
    fn empty() -> S;
}

/// `p + q` on positions, orientations and poses: they chain, they do not add (P2, O2,
/// X2). The bound is on the right operand `Self`.
#[diagnostic::on_unimplemented(
    message = "P2/O2/X2: `{L}` does not add: positions, orientations and poses chain with compose()",
    label = "chained with compose(), not added",
    note = "p_AB.compose(&p_BC) = p_AC, R_AB * R_BC = R_AC, X_AB * X_BC = X_AC (matrix order, P4)"
)]
pub trait P2Chained<L>: sealed::Never {}

/// `a + b` on a relation that does not superpose: gravity fields, motion subspaces,
/// momenta, accelerations at rest (T7). The bound is on the right operand `Self`.
#[diagnostic::on_unimplemented(
    message = "T7: `{L}` does not superpose: only contributions (twists, accelerations, wrenches, inertias of parts of one body) add",
    label = "not a contribution",
    note = "add what the value is made from (the inertias of the parts, then momentum(); the subspaces' twists s * qd); gravity is one field"
)]
pub trait T7NotSuperposed<L>: sealed::Never {}

/// `x *= y` on an orientation or pose: a composition relates other frames than its left
/// operand (O2, X2). The bound is on the right operand `Self`.
#[diagnostic::on_unimplemented(
    message = "O2/X2: no `*=` on `{L}`: X_AB * X_BC is X_AC, another relation than X_AB",
    label = "composition in place",
    note = "bind the composition to a name of its own: let x_ac = x_ab * x_bc (or x_ab.compose(&x_bc))"
)]
pub trait X2ComposeInPlace<L>: sealed::Never {}

/// `v.linear().change_point(&p)` or `w.moment().change_point(&p)`: half of a spatial
/// vector cannot move to another point alone (T4, F2). The bound is on the argument.
#[diagnostic::on_unimplemented(
    message = "T4/F2: `{L}` alone cannot change point: the velocity of another point needs the angular velocity, the moment about another point needs the force",
    label = "half of a spatial vector",
    note = "change_point the whole Twist or Wrench, then take its linear() or moment()"
)]
pub trait T4HalfChangePoint<L>: sealed::Never {}

/// A change of coordinates of an [`AtRest`](crate::semantics::AtRest) value: the
/// at-rest proof is for the value it was made from (I1). The bound is on the argument.
#[diagnostic::on_unimplemented(
    message = "I1: `{L}` is a proof about one acceleration: it has no change of point or coordinates",
    label = "an at-rest proof",
    note = "move the acceleration and its twist first, then AtRest::new(&a, &v) on the moved pair"
)]
pub trait I1AtRestFrames<L>: sealed::Never {}

/// `Inertia::zero()` and `inertia.inverse()`: an inertia is of a body; it has neither
/// a zero nor an inverse relation (I2). The bound is on the inertia `Self`.
#[diagnostic::on_unimplemented(
    message = "I2: `{Self}` has no zero and no inverse: an inertia is of a body, and adds only with the inertias of its parts",
    label = "no zero or inverse inertia",
    note = "a link without mass has no inertia (Option); sum the parts of one body with lump_into() and +; solve with as_coords() outside the types"
)]
pub trait I2ZeroOrInverse: sealed::Never {
    /// Never called: the trait has no implementation.
    #[doc(hidden)]
    fn refused<R>() -> R;
}

/// `a.compose(&b)` on accelerations: the coupling term is missing (A1). The bound is on
/// the argument `Self`.
#[diagnostic::on_unimplemented(
    message = "A1: accelerations do not compose like twists: A(C wrt E) = A(D wrt E) + A(C wrt D) + V(D wrt E) × V(C wrt D)",
    label = "no plain composition",
    note = "a_ED.compose_moving(&v_ED, &a_DC, &v_DC) adds the coupling term; the term alone is v_ED.cross_motion(&v_DC)"
)]
pub trait A1Composition<L>: sealed::Never {}

/// `r.express_in(&q)` on an orientation: its coordinates are always in its reference
/// frame (O3).
#[diagnostic::on_unimplemented(
    message = "O3: an orientation is always expressed in its reference frame: it has no express_in",
    label = "no change of basis",
    note = "change the reference frame with change_ref_orientation_frame(&Orientation<CurrentRef, NewRef>) or compose"
)]
pub trait O3ExpressIn<L>: sealed::Never {}

/// `w.inverse()` on a wrench: the opposite wrench is the reaction (F5).
#[diagnostic::on_unimplemented(
    message = "F5: a wrench has no inverse: the equal and opposite wrench is exerted by the other body, reaction()",
    label = "no inverse",
    note = "w.reaction() turns Wrench(on B by A) into Wrench(on A by B); a resultant (by Net) has none"
)]
pub trait F5Inverse: sealed::Never {}

/// `w.compose(&v)` on wrenches: wrenches on one body superpose (F1). The bound is on the
/// argument `Self`.
#[diagnostic::on_unimplemented(
    message = "F1: wrenches do not compose: wrenches acting on one body, at one point, in one basis superpose with +",
    label = "no composition of wrenches",
    note = "move wrenches to one point (change_point, transform_by) and add them; collect several sources with into_partial()"
)]
pub trait F1Composition<L>: sealed::Never {}

/// An operation semdyn had and removed because it broke a rule, kept so that a call
/// names the rule and the replacement. `O` names the operation (see each use).
#[diagnostic::on_unimplemented(
    message = "G2: `{O}` is gone: it let a value through without the check its rule needs",
    label = "removed",
    note = "the refusal's docs name the replacement: assume_from_axis_angle / assume_pose (named assertions), into_partial (F1), try_add (checked), set_inertia / assume_inertial (G3)"
)]
pub trait G2Removed<O>: sealed::Never {
    /// Never called: the trait has no implementation.
    #[doc(hidden)]
    fn refused<R>(&self) -> R;
}

/// The operations [`G2Removed`] names.
pub mod removed {
    /// `Orientation::from_axis_angle`: asserted how two frames are related without the
    /// name saying so (and built `Orientation<B, B>` other than the identity, O1); now
    /// `assume_from_axis_angle`.
    #[derive(Debug)]
    pub enum FromAxisAngle {}
    /// `model::rotation::pose`: `assume_from_raw` under another name; now `assume_pose`.
    #[derive(Debug)]
    pub enum Pose {}
    /// `Wrench::into_net`: made one contribution pass for the resultant (F1); now
    /// `into_partial`, a partial sum.
    #[derive(Debug)]
    pub enum IntoNet {}
    /// The checked twin's `*_unchecked` operations: wrote plausible tags on any operands
    /// (G3); now only the checked ones.
    #[derive(Debug)]
    pub enum Unchecked {}
    /// `try_sub`, `try_add_term`, `try_sub_term`: a difference of relations is none, a
    /// term adds only to terms (T7, A1).
    #[derive(Debug)]
    pub enum TermOrDifference {}
    /// `Model::inertial_mut`: wrote any link's inertia into another (G3); now
    /// `set_inertia` (checked) or `assume_inertial`.
    #[derive(Debug)]
    pub enum InertialMut {}
}

/// `a.inverse()` on an acceleration: relative to the other body it needs the twists
/// (A2).
#[diagnostic::on_unimplemented(
    message = "A2: an acceleration has no inverse: seen from the other body it needs the twists",
    label = "no inverse",
    note = "compose_moving(&v, &a, &v) with the twists, or express_in()/transform_by() for a change of coordinates only"
)]
pub trait A2Inverse<L>: sealed::Never {}

/// `a + b` on checked values: the tags are compared when the program runs, so the sum
/// returns a `Result` (T7, G3). The bound is on the right operand `Self`.
#[diagnostic::on_unimplemented(
    message = "T7/G3: checked values have no `+` (`{L}` + `{Self}`): their tags are compared when the program runs, and a refused sum must be an error",
    label = "checked superposition is try_add",
    note = "a.try_add(&b)? adds relations with identical tags (T7) and returns the SemanticError naming the tag that differs; poses, positions and orientations chain with compose()"
)]
pub trait G3CheckedSum<L>: sealed::Never {}

/// `g.inverse()` on gravity: a field has no inverse; `-g` is the fixed base's
/// acceleration (A1).
#[diagnostic::on_unimplemented(
    message = "A1: gravity has no inverse: `{L}` is one field, and `-g` is the acceleration of the fixed base relative to a free-falling frame",
    label = "no inverse",
    note = "gravity_as_base_acceleration(&g, &fixed) makes the base acceleration, with the proof that the base is fixed to the world"
)]
pub trait A1GravityInverse<L>: sealed::Never {}

/// `h.inverse()` on a momentum: `I·V(B wrt W)` is of body B; there is no momentum of W
/// relative to B made from it (I1).
#[diagnostic::on_unimplemented(
    message = "I1: a momentum has no inverse: `{L}` is I·V of its body, and the other body's momentum needs the other body's inertia",
    label = "no inverse",
    note = "the momentum of B relative to another observer is inertia.momentum(&v) with that observer's twist of B"
)]
pub trait I1MomentumInverse<L>: sealed::Never {}

/// An operation of a relation called on a [`Term`](crate::semantics::Term) of it (A1,
/// I1): a term is a part of the relation, not the relation.
#[diagnostic::on_unimplemented(
    message = "A1/I1: `{L}` is a Term, not the relation: it has only its coordinates and the sum with other terms",
    label = "a term",
    note = "the operations that need the term (compose_moving, newton_euler) add it themselves"
)]
pub trait A1TermOperation<L>: sealed::Never {}

/// `Default::default()` for a relation: a default would be a zero claim with any tags
/// (G2).
#[diagnostic::on_unimplemented(
    message = "G2: `{Self}` has no default: a default relation would be a wildcard, zero with any tags",
    label = "no default",
    note = "derive relations from others; the zeros that mean something are Twist<_, B, B, _>::zero(), Position<P, P, _>::zero() and the identities"
)]
pub trait G2Default: sealed::Never {
    /// Never called: the trait has no implementation.
    #[doc(hidden)]
    fn refused() -> Self
    where
        Self: Sized;
}

/// Implements the refused vector-space operators (`-x` and `-&x` with the negation
/// bound `$neg`, `a - b`, `&a - b`, `a -= b`, `x / k`, `x /= k`, `k * x`, `k * &x`;
/// `scale`: `x * k`, `&x * k`, `x *= k`; `sum`: `Sum`; `add`: `a + b`
/// and `a += b` for relations that chain; `mul_assign`: `x *= y` for those that compose
/// with `*`; `not_superposed`: `a + b` for relations that are not contributions) on a
/// relation type. `rated` leaves out `x / k` and `k * x`, for a relation a rate
/// multiplies into another one (`qd * s`, a motion subspace).
macro_rules! refuse_vector_ops {
    // A relation that a number multiplies into another one (a subspace, `qd * s`).
    ($ty:ident $gens:tt, $neg:ident, rated $(, $extra:ident)*) => {
        $crate::semantics::refusal::refuse_vector_ops!(@core $ty $gens $neg);
        $crate::semantics::refusal::refuse_vector_ops!(@scale_in_place $ty $gens);
        $crate::semantics::refusal::refuse_vector_ops!(@divide_in_place $ty $gens);
        $($crate::semantics::refusal::refuse_vector_ops!(@$extra $ty $gens);)*
    };
    ($ty:ident $gens:tt, $neg:ident $(, $extra:ident)*) => {
        $crate::semantics::refusal::refuse_vector_ops!(@core $ty $gens $neg);
        $crate::semantics::refusal::refuse_vector_ops!(@left_scale $ty $gens);
        $($crate::semantics::refusal::refuse_vector_ops!(@$extra $ty $gens);)*
    };
    (@core $ty:ident [$($g:ident: $gb:path),*] $neg:ident) => {
        impl<$($g: $gb,)* T: $crate::semantics::Real> Default for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::G2Default,
        {
            fn default() -> Self {
                <Self as $crate::semantics::refusal::G2Default>::refused()
            }
        }

        impl<$($g: $gb,)* T: $crate::semantics::Real> core::ops::Neg for $ty<$($g,)* T>
        where
            Self: $crate::semantics::refusal::$neg,
        {
            type Output = Self;
            fn neg(self) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Sub<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7Difference<Self>,
        {
            type Output = Self;
            fn sub(self, _rhs: R) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::SubAssign<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7Difference<Self>,
        {
            fn sub_assign(&mut self, _rhs: R) {}
        }

        impl<'a, $($g: $gb,)* T: $crate::semantics::Real> core::ops::Neg for &'a $ty<$($g,)* T>
        where
            $ty<$($g,)* T>: $crate::semantics::refusal::$neg,
        {
            type Output = Self;
            fn neg(self) -> Self {
                self
            }
        }

        impl<'a, $($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Sub<R> for &'a $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7Difference<$ty<$($g,)* T>>,
        {
            type Output = Self;
            fn sub(self, _rhs: R) -> Self {
                self
            }
        }
    };
    (@left_scale $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* Factor, T: $crate::semantics::Real> core::ops::Div<Factor> for $ty<$($g,)* T>
        where
            Factor: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn div(self, _k: Factor) -> Self {
                self
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f64>> for f64
        where
            $ty<$($g,)* f64>: $crate::semantics::refusal::T7Scaling<f64>,
        {
            type Output = $ty<$($g,)* f64>;
            fn mul(self, x: $ty<$($g,)* f64>) -> $ty<$($g,)* f64> {
                x
            }
        }

        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f32>> for f32
        where
            $ty<$($g,)* f32>: $crate::semantics::refusal::T7Scaling<f32>,
        {
            type Output = $ty<$($g,)* f32>;
            fn mul(self, x: $ty<$($g,)* f32>) -> $ty<$($g,)* f32> {
                x
            }
        }

        impl<'a, $($g: $gb,)*> core::ops::Mul<&'a $ty<$($g,)* f64>> for f64
        where
            $ty<$($g,)* f64>: $crate::semantics::refusal::T7Scaling<f64>,
        {
            type Output = &'a $ty<$($g,)* f64>;
            fn mul(self, x: &'a $ty<$($g,)* f64>) -> &'a $ty<$($g,)* f64> {
                x
            }
        }

        // An integer literal (`-1 * x`) would otherwise find no `Mul` and name no rule.
        impl<$($g: $gb,)*> core::ops::Mul<$ty<$($g,)* f64>> for i32
        where
            $ty<$($g,)* f64>: $crate::semantics::refusal::T7Scaling<i32>,
        {
            type Output = $ty<$($g,)* f64>;
            fn mul(self, x: $ty<$($g,)* f64>) -> $ty<$($g,)* f64> {
                x
            }
        }

        $crate::semantics::refusal::refuse_vector_ops!(@divide_in_place $ty [$($g: $gb),*]);
    };
    (@divide_in_place $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* Factor, T: $crate::semantics::Real> core::ops::DivAssign<Factor> for $ty<$($g,)* T>
        where
            Factor: $crate::semantics::refusal::T7Scaling<Self>,
        {
            fn div_assign(&mut self, _k: Factor) {}
        }
    };
    (@scale $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* Factor, T: $crate::semantics::Real> core::ops::Mul<Factor> for $ty<$($g,)* T>
        where
            Factor: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn mul(self, _k: Factor) -> Self {
                self
            }
        }

        impl<'a, $($g: $gb,)* Factor, T: $crate::semantics::Real> core::ops::Mul<Factor> for &'a $ty<$($g,)* T>
        where
            Factor: $crate::semantics::refusal::T7Scaling<$ty<$($g,)* T>>,
        {
            type Output = Self;
            fn mul(self, _k: Factor) -> Self {
                self
            }
        }

        $crate::semantics::refusal::refuse_vector_ops!(@scale_in_place $ty [$($g: $gb),*]);
    };
    (@scale_in_place $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* Factor, T: $crate::semantics::Real> core::ops::MulAssign<Factor> for $ty<$($g,)* T>
        where
            Factor: $crate::semantics::refusal::T7Scaling<Self>,
        {
            fn mul_assign(&mut self, _k: Factor) {}
        }
    };
    (@sum $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* A, T: $crate::semantics::Real> core::iter::Sum<A> for $ty<$($g,)* T>
        where
            A: $crate::semantics::refusal::T7EmptySum<Self>,
        {
            fn sum<I: Iterator<Item = A>>(_iter: I) -> Self {
                A::empty()
            }
        }
    };
    (@add $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::P2Chained<Self>,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::AddAssign<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::P2Chained<Self>,
        {
            fn add_assign(&mut self, _rhs: R) {}
        }

        impl<'a, $($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for &'a $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::P2Chained<$ty<$($g,)* T>>,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }
    };
    (@mul_assign $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::MulAssign<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::X2ComposeInPlace<Self>,
        {
            fn mul_assign(&mut self, _rhs: R) {}
        }
    };
    (@not_superposed $ty:ident [$($g:ident: $gb:path),*]) => {
        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7NotSuperposed<Self>,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }

        impl<$($g: $gb,)* R, T: $crate::semantics::Real> core::ops::AddAssign<R> for $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7NotSuperposed<Self>,
        {
            fn add_assign(&mut self, _rhs: R) {}
        }

        impl<'a, $($g: $gb,)* R, T: $crate::semantics::Real> core::ops::Add<R> for &'a $ty<$($g,)* T>
        where
            R: $crate::semantics::refusal::T7NotSuperposed<$ty<$($g,)* T>>,
        {
            type Output = Self;
            fn add(self, _rhs: R) -> Self {
                self
            }
        }
    };
}

pub(crate) use refuse_vector_ops;

/// The refused vector-space operators (`-x`, `a - b`, `x * k`, `x / k`, `k * x`) on a
/// wrapper of a relation that is not the relation itself (`Term<R>`, `AtRest<R>`).
macro_rules! refuse_wrapper_ops {
    ($wrapper:ident) => {
        impl<R> core::ops::Neg for $wrapper<R>
        where
            Self: $crate::semantics::refusal::T1Negation,
        {
            type Output = Self;
            fn neg(self) -> Self {
                self
            }
        }

        impl<R, X> core::ops::Sub<X> for $wrapper<R>
        where
            X: $crate::semantics::refusal::T7Difference<Self>,
        {
            type Output = Self;
            fn sub(self, _rhs: X) -> Self {
                self
            }
        }

        impl<R, K> core::ops::Mul<K> for $wrapper<R>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn mul(self, _k: K) -> Self {
                self
            }
        }

        impl<R, K> core::ops::Div<K> for $wrapper<R>
        where
            K: $crate::semantics::refusal::T7Scaling<Self>,
        {
            type Output = Self;
            fn div(self, _k: K) -> Self {
                self
            }
        }

        impl<R> core::ops::Mul<$wrapper<R>> for f64
        where
            $wrapper<R>: $crate::semantics::refusal::T7Scaling<f64>,
        {
            type Output = $wrapper<R>;
            fn mul(self, x: $wrapper<R>) -> $wrapper<R> {
                x
            }
        }
    };
}

pub(crate) use refuse_wrapper_ops;
