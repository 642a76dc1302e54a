//! [`MotionSubspace`]: a joint's twist per unit rate (Featherstone's `S`).

use core::ops::Mul;

use super::Real;
use super::acceleration::{Acceleration, Spatial};
use super::coords::MotionCoords;
use super::macros::{frame_changes, relation};
use super::operand::{OrientationOperand, PoseOperand, WrenchOperand, impl_operand};
use super::refusal::refuse_vector_ops;
use super::relation::MotionTags;
use super::rules::{F4Basis, F4Body, F4Point, T5Basis, T5Point};
use super::tags::{Basis, Body, Frame, Point};
use super::twist::Twist;

relation! {
    /// The motion subspace of a joint: the twist of body `Of` relative to body `Wrt`
    /// per unit joint rate, at point `At`, in `In` (Featherstone's `S`).
    ///
    /// | Featherstone | coordinates |
    /// |---|---|
    /// | `S` (`v_J = S·q̇`) | [`MotionCoords`]: the angular and linear parts per unit rate |
    ///
    /// It is not a twist: scaling a twist gives no twist (`-1.0 * v` would be `v`
    /// negated with `v`'s tags), but a subspace times a rate is the joint's twist. A
    /// Jacobian column is a subspace moved to the target
    /// ([`transform_by`](Self::transform_by), T5), and `Sᵀ·f` is the joint's share of a
    /// wrench ([`dot`](Self::dot), F4).
    ///
    /// ```
    /// use semdyn::semantics::{MotionCoords, MotionSubspace, Twist};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { link Upper; link Lower; }
    /// // A revolute joint about the lower link's z axis.
    /// let s = MotionSubspace::<Lower, Lower, Upper, Lower>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::z(), linear: Vector3::zeros() });
    /// let v: Twist<Lower, Lower, Upper, Lower> = s * -2.0;
    /// assert_eq!(v.as_coords().angular.z, -2.0);
    /// ```
    MotionSubspace [At: Point, Of: Body, Wrt: Body, In: Basis] MotionCoords,
    MotionSubspace(MotionTags { at: At::TAG, of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}

impl_operand!(MotionSubspaceOperand for MotionSubspace [At: Point, Of: Body, Wrt: Body, In: Basis] MotionCoords<T>);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> Mul<T>
    for MotionSubspace<At, Of, Wrt, In, T>
{
    type Output = Twist<At, Of, Wrt, In, T>;

    /// The joint's twist at rate `rate`: `S·q̇`.
    #[inline]
    fn mul(self, rate: T) -> Twist<At, Of, Wrt, In, T> {
        self.twist(rate)
    }
}

/// `q̇·S`, the same twist as `S·q̇`.
impl<At: Point, Of: Body, Wrt: Body, In: Basis> Mul<MotionSubspace<At, Of, Wrt, In, f64>> for f64 {
    type Output = Twist<At, Of, Wrt, In, f64>;

    #[inline]
    fn mul(self, s: MotionSubspace<At, Of, Wrt, In, f64>) -> Twist<At, Of, Wrt, In, f64> {
        s.twist(self)
    }
}

refuse_vector_ops!(MotionSubspace [At: Point, Of: Body, Wrt: Body, In: Basis], T1Negation, rated, not_superposed);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> MotionSubspace<At, Of, Wrt, In, T> {
    /// The joint's twist at rate `rate`: `S·q̇`.
    #[inline]
    pub fn twist(&self, rate: T) -> Twist<At, Of, Wrt, In, T> {
        Twist::assume_from_raw(self.coords.scale(rate))
    }

    /// F4: the pairing `Sᵀ·f` with a wrench on the same body, at the same point, in the
    /// same basis: the joint's generalised force.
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
}

frame_changes! {
    MotionSubspace [Of: Body, Wrt: Body] T5Point, T5Basis;
    /// T5: the same subspace in the rotation's reference basis.
    express_in;
    /// T5: the Plücker motion transform, as for twists: with the pose of a frame whose
    /// origin is `At` and whose axes are `In`, the subspace at the other frame's origin
    /// in its axes (a Jacobian column moved to the target).
    transform_by;
    /// T5 by the inverse of a pose: what [`transform_by`](Self::transform_by) gives for
    /// `x.inverse()`, for `x` the pose of the other frame in the one whose origin is
    /// `At` and whose axes are `In`, without forming the inverse.
    transform_by_inverse;
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> MotionSubspace<At, Of, Wrt, In, T> {
    /// The joint's acceleration at `q̈`, `S·q̈`: the acceleration of `Of` relative to
    /// `Wrt` from the joint alone. The joints semdyn models (revolute, prismatic) keep
    /// their axis fixed in both bodies, so `S` is constant relative to `Wrt` and the
    /// joint adds no `Ṡ·q̇`; at any point and in any basis, the coordinates are those
    /// of that acceleration at this instant (a change of coordinates is linear).
    #[inline]
    pub fn acceleration(&self, qdd: T) -> Acceleration<At, Of, Wrt, In, Spatial, T> {
        Acceleration::assume_from_raw(self.coords.scale(qdd))
    }
}
