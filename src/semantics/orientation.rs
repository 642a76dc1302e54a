//! `Orientation([e], [f])`: the orientation of frame `[e]` relative to frame `[f]`.

use core::ops::Mul;

use nalgebra::{Rotation3, Unit, Vector3};

use super::Real;
use super::macros::relation;
use super::operand::OrientationOperand;
use super::operand::impl_operand;
use super::refusal::refuse_vector_ops;
use super::relation::OrientationTags;
use super::rules::{G2Zero, O2Chain, O4Frame, O4RefFrame};
use super::tags::Basis;

relation! {
    /// The orientation of frame `Of` relative to frame `Wrt`; coordinates are always in
    /// `Wrt` (O3), so there is no basis parameter.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Orientation([Of], [Wrt])` | `R_WrtOf` | `Rotation3`: columns are `Of`'s axes in `Wrt`; maps coordinates in `Of` to coordinates in `Wrt` |
    ///
    /// `*` is composition in matrix order (`R_AB * R_BC = R_AC`), the same as
    /// [`compose`](Self::compose).
    ///
    /// ```
    /// use semdyn::semantics::{Orientation, World};
    /// use nalgebra::{Vector3, Unit};
    /// semdyn::tags! { basis Upper; basis Lower; }
    /// let r_world_upper = Orientation::<Upper, World>::assume_from_axis_angle(&Vector3::z_axis(), 0.5);
    /// let r_upper_lower = Orientation::<Lower, Upper>::assume_from_axis_angle(&Vector3::z_axis(), 0.25);
    /// let r_world_lower: Orientation<Lower, World> = r_world_upper * r_upper_lower;
    /// assert!((r_world_lower.angle() - 0.75).abs() < 1e-15);
    /// ```
    Orientation [Of: Basis, Wrt: Basis] Rotation3,
    Orientation(OrientationTags { of: Of::TAG, wrt: Wrt::TAG })
}

impl<Of: Basis, Wrt: Basis, T: Real> Orientation<Of, Wrt, T> {
    /// The orientation of a frame relative to itself (G2: only of a frame relative to
    /// itself).
    #[inline]
    pub fn identity() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(Rotation3::identity())
    }
}

impl_operand!(OrientationOperand for Orientation [Of: Basis, Wrt: Basis] Rotation3<T>);
refuse_vector_ops!(Orientation [Of: Basis, Wrt: Basis], O1Negation, sum, add, mul_assign);

impl<Of: Basis, Wrt: Basis, T: Real> Orientation<Of, Wrt, T> {
    /// Asserts that `Of` is `Wrt` rotated by `angle` (right hand) about `axis`, given in
    /// `Wrt` (escape hatch, as [`assume_from_raw`](Self::assume_from_raw): nothing
    /// checks that the two frames are so related; `Orientation<B, B>` is the identity).
    #[inline]
    pub fn assume_from_axis_angle(axis: &Unit<Vector3<T>>, angle: T) -> Self {
        Self::assume_from_raw(Rotation3::from_axis_angle(axis, angle))
    }

    /// Removed (G2, O1): see [`assume_from_axis_angle`](Self::assume_from_axis_angle).
    #[doc(hidden)]
    pub fn from_axis_angle<A>(axis: &A, _angle: T) -> Self
    where
        A: super::refusal::G2Removed<super::refusal::removed::FromAxisAngle>,
    {
        super::refusal::G2Removed::refused(axis)
    }

    /// O1: the orientation of `Wrt` relative to `Of` (the transpose).
    #[inline]
    pub fn inverse(&self) -> Orientation<Wrt, Of, T> {
        Orientation::assume_from_raw(self.coords.inverse())
    }

    /// O2: `R_AB.compose(R_BC) = R_AC` (matrix order).
    #[inline]
    pub fn compose<R>(&self, rhs: &R) -> Orientation<R::Of, Wrt, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Wrt: O2Chain<Of>,
    {
        Orientation::assume_from_raw(self.coords * rhs.operand_coords())
    }

    /// O4: replaces the frame `Of` by `New`, given the orientation of `New` relative to `Of`.
    #[inline]
    pub fn change_orientation_frame<Q>(&self, q: &Q) -> Orientation<Q::Of, Wrt, T>
    where
        Q: OrientationOperand<Scalar = T>,
        Q::Wrt: O4Frame<Of>,
    {
        Orientation::assume_from_raw(self.coords * q.operand_coords())
    }

    /// O4: replaces the reference frame `Wrt` by `New`, given the orientation of `Wrt`
    /// relative to `New`.
    #[inline]
    pub fn change_ref_orientation_frame<Q>(&self, q: &Q) -> Orientation<Of, Q::Wrt, T>
    where
        Q: OrientationOperand<Scalar = T>,
        Q::Of: O4RefFrame<Wrt>,
    {
        Orientation::assume_from_raw(q.operand_coords() * self.coords)
    }

    /// Refused (O3): an orientation is always expressed in its reference frame.
    #[doc(hidden)]
    pub fn express_in<R>(&self, _r: &R) -> Self
    where
        R: super::refusal::O3ExpressIn<Self>,
    {
        *self
    }

    /// The rotation angle in `[0, π]` (independent of the frames' order).
    #[inline]
    pub fn angle(&self) -> T {
        self.coords.angle()
    }
}

impl<A: Basis, B: Basis, R, T: Real> Mul<R> for Orientation<B, A, T>
where
    R: OrientationOperand<Scalar = T>,
    R::Wrt: O2Chain<B>,
{
    type Output = Orientation<R::Of, A, T>;

    /// O2: `R_AB * R_BC = R_AC`.
    #[inline]
    fn mul(self, rhs: R) -> Orientation<R::Of, A, T> {
        self.compose(&rhs)
    }
}
