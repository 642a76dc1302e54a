//! `Position(e, f, [r])`: the position of point `e` relative to point `f`, in `[r]`.

use nalgebra::Vector3;

use super::Real;
use super::macros::relation;
use super::orientation::Orientation;
use super::pose::Pose;
use super::relation::PositionTags;
use super::rules::{P2Chain, P3Basis, P5Basis, P5Point, P6Basis, P6RefPoint, P7Basis};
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

impl<P: Point, In: Basis, T: Real> Position<P, P, In, T> {
    /// The position of a point relative to itself: zero.
    #[inline]
    pub fn zero() -> Self {
        Self::assume_from_raw(Vector3::zeros())
    }
}

impl<Of: Point, Wrt: Point, In: Basis, T: Real> Position<Of, Wrt, In, T> {
    /// P1: the position of `Wrt` relative to `Of` (coordinates negated, basis kept).
    #[inline]
    pub fn inverse(&self) -> Position<Wrt, Of, In, T> {
        Position::assume_from_raw(-self.coords)
    }

    /// P2, P3, P4: `p_GF.compose(p_FE) = p_GE` (matrix order: this position's point
    /// is the right operand's reference point), both in one basis.
    #[inline]
    pub fn compose<E: Point, F2: Point, In2: Basis>(
        &self,
        rhs: &Position<E, F2, In2, T>,
    ) -> Position<E, Wrt, In, T>
    where
        F2: P2Chain<Of>,
        In2: P3Basis<In>,
    {
        Position::assume_from_raw(self.coords + rhs.coords)
    }

    /// P5: moves the target point: given the position of `New` relative to `Of`, the
    /// position of `New` relative to `Wrt`.
    #[inline]
    pub fn change_point<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
    ) -> Position<New, Wrt, In, T>
    where
        Old: P5Point<Of>,
        In2: P5Basis<In>,
    {
        Position::assume_from_raw(self.coords + q.coords)
    }

    /// P6: moves the reference point: given the position of `Wrt` relative to `New`,
    /// the position of `Of` relative to `New`.
    #[inline]
    pub fn change_ref_point<Old: Point, New: Point, In2: Basis>(
        &self,
        q: &Position<Old, New, In2, T>,
    ) -> Position<Of, New, In, T>
    where
        Old: P6RefPoint<Wrt>,
        In2: P6Basis<In>,
    {
        Position::assume_from_raw(q.coords + self.coords)
    }

    /// P7: the same position in basis `To`, given the orientation of `In` relative to `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Position<Of, Wrt, To, T>
    where
        From: P7Basis<In>,
    {
        Position::assume_from_raw(r.as_coords() * self.coords)
    }

    /// P6 + P7: re-references and re-expresses in one step with the pose of a frame
    /// whose origin is `Wrt` and whose axes are `In`: the position of `Of` relative to
    /// `Dst`'s origin, in `Dst`'s axes (`R·p + t`).
    #[inline]
    pub fn transform_by<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Position<Of, Dst::Origin, Dst::Axes, T>
    where
        Src::Origin: P6RefPoint<Wrt>,
        Src::Axes: P7Basis<In>,
    {
        Position::assume_from_raw(x.as_coords().transform_point(&self.coords))
    }

    /// The distance between the two points (independent of the basis).
    #[inline]
    pub fn norm(&self) -> T {
        self.coords.norm()
    }
}
