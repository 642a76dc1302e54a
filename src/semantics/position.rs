//! `Position(e, f, [r])`: the position of point `e` relative to point `f`, in `[r]`.

use nalgebra::Vector3;

use super::Real;
use super::macros::relation;
use super::operand::{OrientationOperand, PoseOperand, PositionOperand, impl_operand};
use super::refusal::refuse_vector_ops;
use super::relation::PositionTags;
use super::rules::{G2Zero, P2Chain, P3Basis, P5Basis, P5Point, P6Basis, P6RefPoint, P7Basis};
use super::tags::{Basis, Frame, Point};

relation! {
    /// The position of point `Of` relative to point `Wrt`, with coordinates in `In`.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Position(Of, Wrt, [In])` | `p_WrtOf_In` | `Vector3`: from `Wrt` to `Of`, in `In` |
    ///
    /// Bodies are dropped from De Laet's tag: instantaneous geometry does not need
    /// them. There is no `Add` and no `Neg`: chaining is [`compose`](Self::compose),
    /// reversing is [`inverse`](Self::inverse) (P1), which changes the type.
    ///
    /// ```
    /// use semdyn::semantics::{Position, World};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { point Elbow; point Wrist; }
    /// let p_world_elbow = Position::<Elbow, World, World>::assume_from_raw(Vector3::new(0.0, 0.0, 0.3));
    /// let p_elbow_wrist = Position::<Wrist, Elbow, World>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    /// // Matrix order: reference side first (P2, P4).
    /// let p_world_wrist: Position<Wrist, World, World> = p_world_elbow.compose(&p_elbow_wrist);
    /// assert_eq!(*p_world_wrist.as_coords(), Vector3::new(0.2, 0.0, 0.3));
    /// ```
    Position [Of: Point, Wrt: Point, In: Basis] Vector3,
    Position(PositionTags { of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}

impl<Of: Point, Wrt: Point, In: Basis, T: Real> Position<Of, Wrt, In, T> {
    /// The position of a point relative to itself: zero (G2: only of a point relative to
    /// itself).
    #[inline]
    pub fn zero() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(Vector3::zeros())
    }
}

impl_operand!(PositionOperand for Position [Of: Point, Wrt: Point, In: Basis] Vector3<T>);
refuse_vector_ops!(Position [Of: Point, Wrt: Point, In: Basis], P1Negation, scale, sum, add);

impl<Of: Point, Wrt: Point, In: Basis, T: Real> Position<Of, Wrt, In, T> {
    /// P1: the position of `Wrt` relative to `Of` (coordinates negated, basis kept).
    #[inline]
    pub fn inverse(&self) -> Position<Wrt, Of, In, T> {
        Position::assume_from_raw(-self.coords)
    }

    /// P2, P3, P4: `p_GF.compose(p_FE) = p_GE` (matrix order: this position's point
    /// is the right operand's reference point), both in one basis.
    #[inline]
    pub fn compose<R>(&self, rhs: &R) -> Position<R::Of, Wrt, In, T>
    where
        R: PositionOperand<Scalar = T>,
        R::Wrt: P2Chain<Of>,
        R::In: P3Basis<In>,
    {
        Position::assume_from_raw(self.coords + rhs.operand_coords())
    }

    /// P5: moves the target point: given the position of `New` relative to `Of`, the
    /// position of `New` relative to `Wrt`.
    #[inline]
    pub fn change_point<Q>(&self, q: &Q) -> Position<Q::Of, Wrt, In, T>
    where
        Q: PositionOperand<Scalar = T>,
        Q::Wrt: P5Point<Of>,
        Q::In: P5Basis<In>,
    {
        Position::assume_from_raw(self.coords + q.operand_coords())
    }

    /// P6: moves the reference point: given the position of `Wrt` relative to `New`,
    /// the position of `Of` relative to `New`.
    #[inline]
    pub fn change_ref_point<Q>(&self, q: &Q) -> Position<Of, Q::Wrt, In, T>
    where
        Q: PositionOperand<Scalar = T>,
        Q::Of: P6RefPoint<Wrt>,
        Q::In: P6Basis<In>,
    {
        Position::assume_from_raw(q.operand_coords() + self.coords)
    }

    /// P7: the same position in basis `R::Wrt`, given the orientation of `In` relative
    /// to it.
    #[inline]
    pub fn express_in<R>(&self, r: &R) -> Position<Of, Wrt, R::Wrt, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Of: P7Basis<In>,
    {
        Position::assume_from_raw(r.operand_coords() * self.coords)
    }

    /// P6 + P7: re-references and re-expresses in one step with the pose of a frame
    /// whose origin is `Wrt` and whose axes are `In`: the position of `Of` relative to
    /// the other frame's origin, in its axes (`R·p + t`).
    #[inline]
    pub fn transform_by<X>(
        &self,
        x: &X,
    ) -> Position<Of, <X::Wrt as Frame>::Origin, <X::Wrt as Frame>::Axes, T>
    where
        X: PoseOperand<Scalar = T>,
        <X::Of as Frame>::Origin: P6RefPoint<Wrt>,
        <X::Of as Frame>::Axes: P7Basis<In>,
    {
        Position::assume_from_raw(x.operand_coords().transform_point(&self.coords))
    }

    /// The distance between the two points (independent of the basis).
    #[inline]
    pub fn norm(&self) -> T {
        self.coords.norm()
    }
}
