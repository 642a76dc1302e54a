//! `Acceleration(e|C, D, [r])`, spatial or classical (A3).

use super::Real;
use super::coords::MotionCoords;
use super::macros::{relation, superposition};
use super::operand::{
    AccelerationOperand, AngularVelocityOperand, OrientationOperand, PoseOperand, PositionOperand,
    RigidOperand, TwistOperand, impl_operand,
};
use super::refusal::{A1Composition, refuse_vector_ops};
use super::relation::{AccelerationTags, MotionTags};
use super::rules::{
    A1Basis, A1Chain, A1MotionBasis, A1MotionBody, A1MotionPoint, A1MotionRefBody, A1Point, A3Kind,
    A3MotionBasis, A3MotionBody, A3MotionPoint, A3MotionRefBody, G2Zero, T4Basis, T4Point, T5Basis,
    T5Point, T6Of, T6Wrt, T7Basis, T7Body, T7Point, T7RefBody,
};
use super::tags::{Basis, Body, Frame, Point};

pub use super::kind::{AccelKind, Classical, Spatial};

relation! {
    /// The acceleration of body `Of` relative to body `Wrt`, at point `At`, in `In`, of
    /// kind `K` ([`Spatial`] by default, or [`Classical`]).
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Acceleration(At\|Of, Wrt, [In])` | `A_WrtOf_In` (at `At`) | [`MotionCoords`]: angular acceleration, linear part |
    ///
    /// Accelerations do not compose like twists: [`compose_moving`](Self::compose_moving)
    /// takes the twists and adds the coupling term (A1). Spatial and classical kinds
    /// never mix (A3).
    Acceleration [At: Point, Of: Body, Wrt: Body, In: Basis; K: AccelKind = Spatial] MotionCoords,
    Acceleration(AccelerationTags {
        motion: MotionTags { at: At::TAG, of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG },
        kind: K::KIND,
    })
}

impl_operand!(AccelerationOperand for Acceleration [At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind] MotionCoords<T>);
superposition!(Acceleration: AccelerationOperand [At: Point => T7Point, Of: Body => T7Body, Wrt: Body => T7RefBody, In: Basis => T7Basis, K: AccelKind => A3Kind]);

refuse_vector_ops!(Acceleration [At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind], T1Negation, scale, sum);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind, T: Real>
    Acceleration<At, Of, Wrt, In, K, T>
{
    /// The acceleration of a body relative to itself: zero (G2: only of a body relative
    /// to itself).
    #[inline]
    pub fn zero() -> Self
    where
        Wrt: G2Zero<Of>,
    {
        Self::assume_from_raw(MotionCoords::zero())
    }
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind, T: Real>
    Acceleration<At, Of, Wrt, In, K, T>
{
    /// T5: the same acceleration in basis `R::Wrt` (a change of coordinates at one
    /// instant; the observer `Wrt` is unchanged, A2).
    #[inline]
    pub fn express_in<R>(&self, r: &R) -> Acceleration<At, Of, Wrt, R::Wrt, K, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Of: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.rotate(r.operand_coords()))
    }

    /// T6: relabels the reference body `Wrt` as `P::B`, rigidly attached to it.
    #[inline]
    pub fn rebase_rigid<P>(&self, _r: &P) -> Acceleration<At, Of, P::B, In, K, T>
    where
        P: RigidOperand,
        P::A: T6Wrt<Wrt>,
    {
        Acceleration::assume_from_raw(self.coords)
    }

    /// T6: relabels the body `Of` as `P::B`, rigidly attached to it.
    #[inline]
    pub fn rebody_rigid<P>(&self, _r: &P) -> Acceleration<At, P::B, Wrt, In, K, T>
    where
        P: RigidOperand,
        P::A: T6Of<Of>,
    {
        Acceleration::assume_from_raw(self.coords)
    }

    /// T4 (spatial only, A3): the same spatial acceleration at point `Q::Of`, given the
    /// position of that point relative to `At` in the acceleration's basis.
    #[inline]
    pub fn change_point<Q>(&self, q: &Q) -> Acceleration<Q::Of, Of, Wrt, In, Spatial, T>
    where
        K: A3Kind<Spatial>,
        Q: PositionOperand<Scalar = T>,
        Q::Wrt: T4Point<At>,
        Q::In: T4Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.shift(q.operand_coords()))
    }

    /// T5 (spatial only, A3): the Plücker motion transform, as for twists.
    #[inline]
    pub fn transform_by<X>(
        &self,
        x: &X,
    ) -> Acceleration<<X::Wrt as Frame>::Origin, Of, Wrt, <X::Wrt as Frame>::Axes, Spatial, T>
    where
        K: A3Kind<Spatial>,
        X: PoseOperand<Scalar = T>,
        <X::Of as Frame>::Origin: T5Point<At>,
        <X::Of as Frame>::Axes: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.transform(x.operand_coords()))
    }

    /// T5 by the inverse of a pose, as for twists
    /// ([`Twist::transform_by_inverse`](crate::semantics::Twist::transform_by_inverse)).
    #[inline]
    pub fn transform_by_inverse<X>(
        &self,
        x: &X,
    ) -> Acceleration<<X::Of as Frame>::Origin, Of, Wrt, <X::Of as Frame>::Axes, Spatial, T>
    where
        K: A3Kind<Spatial>,
        X: PoseOperand<Scalar = T>,
        <X::Wrt as Frame>::Origin: T5Point<At>,
        <X::Wrt as Frame>::Axes: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.transform_inverse(x.operand_coords()))
    }

    /// A1: `a_EC = a_ED + a_DC + v_ED ×ₘ v_DC`, from this acceleration `a_ED`, its twist
    /// `v_ED`, and the acceleration and twist of `C` relative to `D` (same point, same
    /// basis). Spatial accelerations only (A3).
    ///
    /// ```
    /// use semdyn::semantics::{Acceleration, MotionCoords, Twist, World};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { point P; body Disc; body Bead; }
    /// // A disc spinning at 2 rad/s about z; a bead at the axis sliding along x at 1 m/s.
    /// let v_wd = Twist::<P, Disc, World, World>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::new(0.0, 0.0, 2.0), linear: Vector3::zeros() });
    /// let v_db = Twist::<P, Bead, Disc, World>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::zeros(), linear: Vector3::new(1.0, 0.0, 0.0) });
    /// let a_wd = Acceleration::<P, Disc, World, World>::assume_from_raw(MotionCoords::zero());
    /// let a_db = Acceleration::<P, Bead, Disc, World>::assume_from_raw(MotionCoords::zero());
    /// let a_wb = a_wd.compose_moving(&v_wd, &a_db, &v_db);
    /// // The coupling term ω × v = 2 ẑ × 1 x̂ = 2 ŷ (spatial) ...
    /// assert_eq!(a_wb.as_coords().linear, Vector3::new(0.0, 2.0, 0.0));
    /// // ... and the bead's classical acceleration is the Coriolis 2ω × v = 4 ŷ (A3).
    /// let v_wb = v_wd.compose(&v_db);
    /// assert_eq!(a_wb.to_classical(&v_wb).as_coords().linear, Vector3::new(0.0, 4.0, 0.0));
    /// ```
    #[inline]
    pub fn compose_moving<V, A, W>(
        &self,
        v_ed: &V,
        a_dc: &A,
        v_dc: &W,
    ) -> Acceleration<At, A::Of, Wrt, In, Spatial, T>
    where
        K: A3Kind<Spatial>,
        A: AccelerationOperand<Scalar = T>,
        A::K: A3Kind<Spatial>,
        A::At: A1Point<At>,
        A::Wrt: A1Chain<Of>,
        A::In: A1Basis<In>,
        V: TwistOperand<Scalar = T>,
        V::At: A1MotionPoint<At>,
        V::Of: A1MotionBody<Of>,
        V::Wrt: A1MotionRefBody<Wrt>,
        V::In: A1MotionBasis<In>,
        W: TwistOperand<Scalar = T>,
        W::At: A1MotionPoint<At>,
        W::Of: A1MotionBody<A::Of>,
        W::Wrt: A1MotionRefBody<A::Wrt>,
        W::In: A1MotionBasis<In>,
    {
        let coupling = v_ed.operand_coords().cross_motion(v_dc.operand_coords());
        Acceleration::assume_from_raw(self.coords.add(a_dc.operand_coords()).add(&coupling))
    }

    /// A3: the classical acceleration of the same motion, given its twist
    /// (`a_point = a_spatial + ω × v`).
    #[inline]
    pub fn to_classical<V>(&self, v: &V) -> Acceleration<At, Of, Wrt, In, Classical, T>
    where
        K: A3Kind<Spatial>,
        V: TwistOperand<Scalar = T>,
        V::At: A3MotionPoint<At>,
        V::Of: A3MotionBody<Of>,
        V::Wrt: A3MotionRefBody<Wrt>,
        V::In: A3MotionBasis<In>,
    {
        Acceleration::assume_from_raw(self.coords.spatial_to_classical(v.operand_coords()))
    }

    /// A3: the spatial acceleration of the same motion, given its twist.
    #[inline]
    pub fn to_spatial<V>(&self, v: &V) -> Acceleration<At, Of, Wrt, In, Spatial, T>
    where
        K: A3Kind<Classical>,
        V: TwistOperand<Scalar = T>,
        V::At: A3MotionPoint<At>,
        V::Of: A3MotionBody<Of>,
        V::Wrt: A3MotionRefBody<Wrt>,
        V::In: A3MotionBasis<In>,
    {
        Acceleration::assume_from_raw(self.coords.classical_to_spatial(v.operand_coords()))
    }

    /// T4 + A3: moves the point of a *classical* acceleration, which needs the angular
    /// velocity of the same motion (`a' = a + α × p + ω × (ω × p)`).
    #[inline]
    pub fn change_point_with<Q, W>(
        &self,
        q: &Q,
        w: &W,
    ) -> Acceleration<Q::Of, Of, Wrt, In, Classical, T>
    where
        K: A3Kind<Classical>,
        Q: PositionOperand<Scalar = T>,
        Q::Wrt: T4Point<At>,
        Q::In: T4Basis<In>,
        W: AngularVelocityOperand<Scalar = T>,
        W::Of: A3MotionBody<Of>,
        W::Wrt: A3MotionRefBody<Wrt>,
        W::In: A3MotionBasis<In>,
    {
        Acceleration::assume_from_raw(
            self.coords
                .shift_classical(q.operand_coords(), w.operand_coords()),
        )
    }

    /// Refused (A2): an acceleration has no inverse; seen from the other body it needs
    /// the twists.
    #[doc(hidden)]
    pub fn inverse(&self) -> Self
    where
        Self: super::refusal::A2Inverse<Self>,
    {
        *self
    }

    /// Refused (A1): accelerations do not compose like twists; see
    /// [`compose_moving`](Self::compose_moving).
    #[doc(hidden)]
    pub fn compose<R>(&self, _rhs: &R) -> Self
    where
        R: A1Composition<Self>,
    {
        *self
    }
}
