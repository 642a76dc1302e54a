//! `Twist(e|C, D, [r])` and its projections: the point velocity (linear part) and the
//! angular velocity (angular part).

use nalgebra::Vector3;

use super::Real;
use super::acceleration::{Acceleration, Spatial};
use super::coords::MotionCoords;
use super::macros::{frame_changes, relation, superposition};
use super::operand::{
    AngularVelocityOperand, MomentumOperand, OrientationOperand, PointVelocityOperand, PoseOperand,
    PositionOperand, RigidOperand, TwistOperand, WrenchOperand, impl_operand,
};
use super::refusal::refuse_vector_ops;
use super::relation::{AngularTags, MotionTags};
use super::rules::{
    A1Chain, F4Basis, F4Body, F4Inertial, F4Point, G2Zero, T2Basis, T2Chain, T2Point, T3Basis,
    T3Body, T3RefBody, T4Basis, T4Point, T5Basis, T5Point, T6Of, T6Wrt, T7Basis, T7Body, T7Point,
    T7RefBody, T8Basis, T8Body, T8Point, T8RefBody, V2Basis, V2Chain, V2Point, W2Basis, W2Chain,
};
use super::tags::{Basis, Body, Frame, Net, Point};
use super::term::Term;
use super::wrench::Wrench;

relation! {
    /// The twist of body `Of` relative to body `Wrt`, at reference point `At`, with
    /// coordinates in `In`.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Twist(At\|Of, Wrt, [In])` | `V_WrtOf_In` (at `At`) | [`MotionCoords`]: `angular` ω, `linear` = velocity of the point of `Of` at `At` |
    ///
    /// Composition is matrix order, `V_ED.compose(V_DC) = V_EC` (T2); `+` only adds
    /// identical tags (T7); there is no `Neg`: the reverse relation is
    /// [`inverse`](Self::inverse) (T1), which changes the type.
    ///
    /// ```
    /// use semdyn::semantics::{MotionCoords, Twist, World};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { point Ee; body Upper; body Lower; }
    /// let v_world_upper = Twist::<Ee, Upper, World, World>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::new(0.0, 0.0, 1.0),
    ///     linear: Vector3::new(0.1, 0.0, 0.0),
    /// });
    /// let v_upper_lower = Twist::<Ee, Lower, Upper, World>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::new(0.0, 0.0, 0.5),
    ///     linear: Vector3::zeros(),
    /// });
    /// let v_world_lower: Twist<Ee, Lower, World, World> = v_world_upper.compose(&v_upper_lower);
    /// assert_eq!(v_world_lower.as_coords().angular.z, 1.5);
    /// ```
    Twist [At: Point, Of: Body, Wrt: Body, In: Basis] MotionCoords,
    Twist(MotionTags { at: At::TAG, of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}

impl_operand!(TwistOperand for Twist [At: Point, Of: Body, Wrt: Body, In: Basis] MotionCoords<T>);
superposition!(Twist: TwistOperand [At: Point => T7Point, Of: Body => T7Body, Wrt: Body => T7RefBody, In: Basis => T7Basis]);
refuse_vector_ops!(Twist [At: Point, Of: Body, Wrt: Body, In: Basis], T1Negation, scale, sum);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> Twist<At, Of, Wrt, In, T> {
    /// The twist of a body relative to itself: zero (G2: only of a body relative to
    /// itself).
    #[inline]
    pub fn zero() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(MotionCoords::zero())
    }
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> Twist<At, Of, Wrt, In, T> {
    /// T3: assembles a twist from the point velocity and the angular velocity of one
    /// body relative to one reference, in one basis. The point velocity (which carries
    /// every tag) comes first, as in KDL's `Twist(vel, rot)`.
    #[inline]
    pub fn from_parts<A>(linear: &PointVelocity<At, Of, Wrt, In, T>, angular: &A) -> Self
    where
        A: AngularVelocityOperand<Scalar = T>,
        A::Of: T3Body<Of>,
        A::Wrt: T3RefBody<Wrt>,
        A::In: T3Basis<In>,
    {
        Self::assume_from_raw(MotionCoords {
            angular: *angular.operand_coords(),
            linear: *linear.as_coords(),
        })
    }

    /// The angular velocity part.
    #[inline]
    pub fn angular(&self) -> AngularVelocity<Of, Wrt, In, T> {
        AngularVelocity::assume_from_raw(self.coords.angular)
    }

    /// The linear part: the velocity of the point of `Of` at `At`.
    #[inline]
    pub fn linear(&self) -> PointVelocity<At, Of, Wrt, In, T> {
        PointVelocity::assume_from_raw(self.coords.linear)
    }

    /// T1: the twist of `Wrt` relative to `Of`, at the same point, in the same basis.
    #[inline]
    pub fn inverse(&self) -> Twist<At, Wrt, Of, In, T> {
        Twist::assume_from_raw(self.coords.neg())
    }

    /// T2: `V_ED.compose(V_DC) = V_EC`: same point, body chain, same basis.
    #[inline]
    pub fn compose<R>(&self, rhs: &R) -> Twist<At, R::Of, Wrt, In, T>
    where
        R: TwistOperand<Scalar = T>,
        R::At: T2Point<At>,
        R::Wrt: T2Chain<Of>,
        R::In: T2Basis<In>,
    {
        Twist::assume_from_raw(self.coords.add(rhs.operand_coords()))
    }

    /// T4: the same motion seen at point `Q::Of`, given the position of that point
    /// relative to `At` in the twist's basis (`v' = v + ω × p`).
    #[inline]
    pub fn change_point<Q>(&self, q: &Q) -> Twist<Q::Of, Of, Wrt, In, T>
    where
        Q: PositionOperand<Scalar = T>,
        Q::Wrt: T4Point<At>,
        Q::In: T4Basis<In>,
    {
        Twist::assume_from_raw(self.coords.shift(q.operand_coords()))
    }

    /// T6: relabels the reference body `Wrt` as `P::B`, rigidly attached to it.
    #[inline]
    pub fn rebase_rigid<P>(&self, _r: &P) -> Twist<At, Of, P::B, In, T>
    where
        P: RigidOperand,
        P::A: T6Wrt<Wrt>,
    {
        Twist::assume_from_raw(self.coords)
    }

    /// T6: relabels the body `Of` as `P::B`, rigidly attached to it.
    #[inline]
    pub fn rebody_rigid<P>(&self, _r: &P) -> Twist<At, P::B, Wrt, In, T>
    where
        P: RigidOperand,
        P::A: T6Of<Of>,
    {
        Twist::assume_from_raw(self.coords)
    }

    /// T8, A1: the motion cross product `V_ED ×ₘ V_DC`, the coupling term of
    /// acceleration composition: a [`Term`] of `A(C wrt E)`, not the acceleration.
    ///
    /// Chain form only. Featherstone's `v_i × v_J` (with `v_i = V_EC`, `v_J = V_DC`) is
    /// the same number: `v_i × v_J = v_p × v_J` because `v_J × v_J = 0`.
    #[inline]
    pub fn cross_motion<R>(&self, rhs: &R) -> Term<Acceleration<At, R::Of, Wrt, In, Spatial, T>>
    where
        R: TwistOperand<Scalar = T>,
        R::At: T8Point<At>,
        R::In: T8Basis<In>,
        R::Wrt: A1Chain<Of>,
    {
        Term::new(Acceleration::assume_from_raw(
            self.coords.cross_motion(rhs.operand_coords()),
        ))
    }

    /// T8: the force cross product `v ×* h` of this twist with the momentum of the same
    /// motion: the gyroscopic term of Newton–Euler, a [`Term`] of the net wrench on `Of`
    /// at `At`.
    #[inline]
    pub fn cross_force<H>(&self, h: &H) -> Term<Wrench<At, Of, Net, In, T>>
    where
        H: MomentumOperand<Scalar = T>,
        H::At: T8Point<At>,
        H::In: T8Basis<In>,
        H::Of: T8Body<Of>,
        H::Wrt: T8RefBody<Wrt>,
    {
        Term::new(Wrench::assume_from_raw(
            self.coords.cross_force(h.operand_coords()),
        ))
    }

    /// F4: the duality pairing `twist · wrench` with a wrench on the same body, at the
    /// same point, in the same basis. Frame-independent.
    #[inline]
    pub fn dot<W>(&self, w: &W) -> T
    where
        W: WrenchOperand<Scalar = T>,
        W::At: F4Point<At>,
        W::In: F4Basis<In>,
        W::On: F4Body<Of>,
    {
        self.coords.dot(w.operand_coords())
    }

    /// F4: the power of a wrench on `Of` moving with this twist, which must be relative
    /// to an inertial body.
    #[inline]
    pub fn power<W>(&self, w: &W) -> T
    where
        W: WrenchOperand<Scalar = T>,
        W::At: F4Point<At>,
        W::In: F4Basis<In>,
        W::On: F4Body<Of>,
        Wrt: F4Inertial,
    {
        self.coords.dot(w.operand_coords())
    }
}

frame_changes! {
    Twist [Of: Body, Wrt: Body] T5Point, T5Basis;
    /// T5: the same twist in basis `R::Wrt`, given the orientation of `In` relative to it.
    express_in;
    /// T5: the Plücker motion transform (KDL `Frame*Twist`, Featherstone `X`): with the
    /// pose of a frame whose origin is `At` and whose axes are `In`, the twist at the
    /// other frame's origin in its axes. Point and basis change together.
    transform_by;
    /// T5 by the inverse of a pose: what [`transform_by`](Self::transform_by) gives for
    /// `x.inverse()`, for `x` the pose of `Dst` in `Src` (`Src`'s origin at `At`, its
    /// axes `In`), without forming the inverse.
    transform_by_inverse;
}

relation! {
    /// The velocity of the point of body `Of` at `At`, relative to body `Wrt`, in `In`:
    /// the linear part of a twist.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `TranslationalVelocity(At\|Of, Wrt, [In])` | `v_WrtAt_In` | `Vector3` |
    ///
    /// Changing the point needs the angular velocity: do it on the [`Twist`].
    PointVelocity [At: Point, Of: Body, Wrt: Body, In: Basis] Vector3,
    PointVelocity(MotionTags { at: At::TAG, of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}

impl_operand!(PointVelocityOperand for PointVelocity [At: Point, Of: Body, Wrt: Body, In: Basis] Vector3<T>);
superposition!(PointVelocity: PointVelocityOperand [At: Point => T7Point, Of: Body => T7Body, Wrt: Body => T7RefBody, In: Basis => T7Basis]);
refuse_vector_ops!(PointVelocity [At: Point, Of: Body, Wrt: Body, In: Basis], T1Negation, scale, sum);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> PointVelocity<At, Of, Wrt, In, T> {
    /// The velocity of a body relative to itself: zero (G2: only of a body relative to
    /// itself).
    #[inline]
    pub fn zero() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(Vector3::zeros())
    }

    /// Refused (T4): a point velocity alone does not move to another point (it needs
    /// the angular velocity); change the point of the whole [`Twist`].
    #[doc(hidden)]
    pub fn change_point<Q>(&self, _q: &Q) -> Self
    where
        Q: super::refusal::T4HalfChangePoint<Self>,
    {
        *self
    }

    /// V1: the velocity of the same point, now taken as fixed on `Wrt`, relative to `Of`.
    #[inline]
    pub fn inverse(&self) -> PointVelocity<At, Wrt, Of, In, T> {
        PointVelocity::assume_from_raw(-self.coords)
    }

    /// V2: `v_ED.compose(v_DC) = v_EC` for one point, in one basis.
    #[inline]
    pub fn compose<R>(&self, rhs: &R) -> PointVelocity<At, R::Of, Wrt, In, T>
    where
        R: PointVelocityOperand<Scalar = T>,
        R::At: V2Point<At>,
        R::Wrt: V2Chain<Of>,
        R::In: V2Basis<In>,
    {
        PointVelocity::assume_from_raw(self.coords + rhs.operand_coords())
    }

    /// T5: the same velocity in basis `R::Wrt`.
    #[inline]
    pub fn express_in<R>(&self, r: &R) -> PointVelocity<At, Of, Wrt, R::Wrt, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Of: T5Basis<In>,
    {
        PointVelocity::assume_from_raw(r.operand_coords() * self.coords)
    }
}

relation! {
    /// The angular velocity of body `Of` relative to body `Wrt`, in `In`: the angular
    /// part of a twist.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `RotationalVelocity(Of, Wrt, [In])` | `w_WrtOf_In` | `Vector3` |
    AngularVelocity [Of: Body, Wrt: Body, In: Basis] Vector3,
    AngularVelocity(AngularTags { of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}

impl_operand!(AngularVelocityOperand for AngularVelocity [Of: Body, Wrt: Body, In: Basis] Vector3<T>);
superposition!(AngularVelocity: AngularVelocityOperand [Of: Body => T7Body, Wrt: Body => T7RefBody, In: Basis => T7Basis]);
refuse_vector_ops!(AngularVelocity [Of: Body, Wrt: Body, In: Basis], T1Negation, scale, sum);

impl<Of: Body, Wrt: Body, In: Basis, T: Real> AngularVelocity<Of, Wrt, In, T> {
    /// The velocity of a body relative to itself: zero (G2: only of a body relative to
    /// itself).
    #[inline]
    pub fn zero() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(Vector3::zeros())
    }

    /// W1: the angular velocity of `Wrt` relative to `Of`.
    #[inline]
    pub fn inverse(&self) -> AngularVelocity<Wrt, Of, In, T> {
        AngularVelocity::assume_from_raw(-self.coords)
    }

    /// W2: `w_ED.compose(w_DC) = w_EC`, in one basis.
    #[inline]
    pub fn compose<R>(&self, rhs: &R) -> AngularVelocity<R::Of, Wrt, In, T>
    where
        R: AngularVelocityOperand<Scalar = T>,
        R::Wrt: W2Chain<Of>,
        R::In: W2Basis<In>,
    {
        AngularVelocity::assume_from_raw(self.coords + rhs.operand_coords())
    }

    /// T5: the same angular velocity in basis `R::Wrt`.
    #[inline]
    pub fn express_in<R>(&self, r: &R) -> AngularVelocity<Of, Wrt, R::Wrt, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Of: T5Basis<In>,
    {
        AngularVelocity::assume_from_raw(r.operand_coords() * self.coords)
    }
}
