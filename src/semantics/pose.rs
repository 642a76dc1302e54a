//! `Pose({e}, {f})`: the pose of frame `{e}` relative to frame `{f}`.

use core::ops::Mul;

use super::Real;
use super::coords::PoseCoords;
use super::macros::relation;
use super::operand::{OrientationOperand, PoseOperand, PositionOperand, impl_operand};
use super::orientation::Orientation;
use super::position::Position;
use super::refusal::refuse_vector_ops;
use super::relation::PoseTags;
use super::rules::{G2Zero, X1Axes, X1Basis, X1Origin, X1RefAxes, X1RefOrigin, X2Chain};
use super::tags::Frame;

relation! {
    /// The pose of frame `Of` relative to frame `Wrt`, with coordinates in `Wrt`'s axes.
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Pose({Of}, {Wrt})` | `X_WrtOf` | [`PoseCoords`]: `x_wrt = R·x_of + p` |
    ///
    /// The position part goes from `Wrt`'s origin to `Of`'s origin, the orientation part
    /// is that of `Of`'s axes relative to `Wrt`'s axes (X1 holds by construction).
    /// `*` is composition in matrix order (`X_AB * X_BC = X_AC`). There is no `Add`.
    ///
    /// ```
    /// use semdyn::semantics::{Pose, World, PoseCoords};
    /// use nalgebra::{Rotation3, Vector3};
    /// semdyn::tags! { link Base; link Tool; }
    /// let x_world_base = Pose::<Base, World>::assume_from_raw(PoseCoords {
    ///     rotation: Rotation3::identity(),
    ///     translation: Vector3::new(0.0, 0.0, 1.0),
    /// });
    /// let x_base_tool = Pose::<Tool, Base>::assume_from_raw(PoseCoords {
    ///     rotation: Rotation3::from_axis_angle(&Vector3::z_axis(), 1.0),
    ///     translation: Vector3::new(0.5, 0.0, 0.0),
    /// });
    /// let x_world_tool: Pose<Tool, World> = x_world_base * x_base_tool;
    /// assert_eq!(x_world_tool.as_coords().translation, Vector3::new(0.5, 0.0, 1.0));
    /// ```
    Pose [Of: Frame, Wrt: Frame] PoseCoords,
    Pose(PoseTags { of: Of::TAG, wrt: Wrt::TAG })
}

impl<Of: Frame, Wrt: Frame, T: Real> Pose<Of, Wrt, T> {
    /// The pose of a frame relative to itself (G2: only of a frame relative to itself).
    #[inline]
    pub fn identity() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(PoseCoords::identity())
    }
}

impl_operand!(PoseOperand for Pose [Of: Frame, Wrt: Frame] PoseCoords<T>);
refuse_vector_ops!(Pose [Of: Frame, Wrt: Frame], X2Negation, sum, add, mul_assign);

impl<Of: Frame, Wrt: Frame, T: Real> Pose<Of, Wrt, T> {
    /// X1: assembles a pose from the orientation of `Of`'s axes relative to `Wrt`'s axes
    /// and the position of `Of`'s origin relative to `Wrt`'s origin in `Wrt`'s axes.
    #[inline]
    pub fn from_parts<R, P>(orientation: &R, position: &P) -> Self
    where
        R: OrientationOperand<Scalar = T>,
        P: PositionOperand<Scalar = T>,
        R::Of: X1Axes<Of::Axes>,
        R::Wrt: X1RefAxes<Wrt::Axes>,
        P::Of: X1Origin<Of::Origin>,
        P::Wrt: X1RefOrigin<Wrt::Origin>,
        P::In: X1Basis<Wrt::Axes>,
    {
        Self::assume_from_raw(PoseCoords {
            rotation: *orientation.operand_coords(),
            translation: *position.operand_coords(),
        })
    }

    /// The orientation part: `Of`'s axes relative to `Wrt`'s axes.
    #[inline]
    pub fn orientation(&self) -> Orientation<Of::Axes, Wrt::Axes, T> {
        Orientation::assume_from_raw(self.coords.rotation)
    }

    /// The position part: `Of`'s origin relative to `Wrt`'s origin, in `Wrt`'s axes.
    #[inline]
    pub fn position(&self) -> Position<Of::Origin, Wrt::Origin, Wrt::Axes, T> {
        Position::assume_from_raw(self.coords.translation)
    }

    /// X2: the pose of `Wrt` relative to `Of`.
    #[inline]
    pub fn inverse(&self) -> Pose<Wrt, Of, T> {
        Pose::assume_from_raw(self.coords.inverse())
    }

    /// X2: `X_AB.compose(X_BC) = X_AC` (matrix order).
    #[inline]
    pub fn compose<X>(&self, rhs: &X) -> Pose<X::Of, Wrt, T>
    where
        X: PoseOperand<Scalar = T>,
        X::Wrt: X2Chain<Of>,
    {
        Pose::assume_from_raw(self.coords.compose(rhs.operand_coords()))
    }
}

impl<A: Frame, B: Frame, X, T: Real> Mul<X> for Pose<B, A, T>
where
    X: PoseOperand<Scalar = T>,
    X::Wrt: X2Chain<B>,
{
    type Output = Pose<X::Of, A, T>;

    /// X2: `X_AB * X_BC = X_AC`.
    #[inline]
    fn mul(self, rhs: X) -> Pose<X::Of, A, T> {
        self.compose(&rhs)
    }
}
