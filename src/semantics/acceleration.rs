//! `Acceleration(e|C, D, [r])`, spatial or classical (A3).

use super::Real;
use super::assertions::Rigid;
use super::coords::MotionCoords;
use super::macros::{relation, superposition};
use super::orientation::Orientation;
use super::pose::Pose;
use super::position::Position;
use super::relation::{AccelKindId, AccelerationTags, MotionTags};
use super::rules::{
    A1Basis, A1Chain, A1Point, A3Kind, T4Basis, T4Point, T5Basis, T5Point, T6Of, T6Wrt, T7Basis,
    T7Body, T7Point, T7RefBody,
};
use super::tags::{Basis, Body, Frame, Marker, Point};
use super::twist::{AngularVelocity, Twist};

mod sealed {
    pub trait Sealed {}
}

/// The kind of an acceleration: [`Spatial`] or [`Classical`] (sealed).
pub trait AccelKind: Marker + sealed::Sealed {
    /// The kind as a runtime value.
    const KIND: AccelKindId;
}

/// Spatial acceleration (Featherstone): the time derivative of the twist field, taken
/// at a point fixed in the reference body. Shifts point like a twist; composes with the
/// coupling term `v × vJ` (A1). The kind the RNEA uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Spatial;

/// Classical acceleration: the angular acceleration and the acceleration of the
/// material point at the reference point. Differs from spatial by `ω × v` (A3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Classical;

impl Marker for Spatial {
    const NAME: &'static str = "spatial";
}
impl Marker for Classical {
    const NAME: &'static str = "classical";
}
impl sealed::Sealed for Spatial {}
impl sealed::Sealed for Classical {}
impl AccelKind for Spatial {
    const KIND: AccelKindId = AccelKindId::Spatial;
}
impl AccelKind for Classical {
    const KIND: AccelKindId = AccelKindId::Classical;
}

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

superposition!(Acceleration [At: Point => At2: T7Point, Of: Body => Of2: T7Body, Wrt: Body => Wrt2: T7RefBody, In: Basis => In2: T7Basis, K: AccelKind => K2: A3Kind]);

impl<At: Point, B: Body, In: Basis, K: AccelKind, T: Real> Acceleration<At, B, B, In, K, T> {
    /// The acceleration of a body relative to itself: zero.
    #[inline]
    pub fn zero() -> Self {
        Self::assume_from_raw(MotionCoords::zero())
    }
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind, T: Real>
    Acceleration<At, Of, Wrt, In, K, T>
{
    /// T5: the same acceleration in basis `To` (a change of coordinates at one instant;
    /// the observer `Wrt` is unchanged, A2).
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Acceleration<At, Of, Wrt, To, K, T>
    where
        From: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.rotate(r.as_coords()))
    }

    /// T6: relabels the reference body `Wrt` as `New`, rigidly attached to it.
    #[inline]
    pub fn rebase_rigid<W0: Body, New: Body>(
        &self,
        _r: &Rigid<W0, New>,
    ) -> Acceleration<At, Of, New, In, K, T>
    where
        W0: T6Wrt<Wrt>,
    {
        Acceleration::assume_from_raw(self.coords)
    }

    /// T6: relabels the body `Of` as `New`, rigidly attached to it.
    #[inline]
    pub fn rebody_rigid<B0: Body, New: Body>(
        &self,
        _r: &Rigid<B0, New>,
    ) -> Acceleration<At, New, Wrt, In, K, T>
    where
        B0: T6Of<Of>,
    {
        Acceleration::assume_from_raw(self.coords)
    }

    /// T4 (spatial only, A3): the same spatial acceleration at point `New`, given the
    /// position of `New` relative to `At` in the acceleration's basis.
    #[inline]
    pub fn change_point<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
    ) -> Acceleration<New, Of, Wrt, In, Spatial, T>
    where
        K: A3Kind<Spatial>,
        Old: T4Point<At>,
        In2: T4Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.shift(q.as_coords()))
    }

    /// T5 (spatial only, A3): the Plücker motion transform, as for twists.
    #[inline]
    pub fn transform_by<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Acceleration<Dst::Origin, Of, Wrt, Dst::Axes, Spatial, T>
    where
        K: A3Kind<Spatial>,
        Src::Origin: T5Point<At>,
        Src::Axes: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.transform(x.as_coords()))
    }

    /// T5 by the inverse of a pose, as for twists
    /// ([`Twist::transform_by_inverse`](crate::semantics::Twist::transform_by_inverse)).
    #[inline]
    pub fn transform_by_inverse<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Dst, Src, T>,
    ) -> Acceleration<Dst::Origin, Of, Wrt, Dst::Axes, Spatial, T>
    where
        K: A3Kind<Spatial>,
        Src::Origin: T5Point<At>,
        Src::Axes: T5Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.transform_inverse(x.as_coords()))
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
    pub fn compose_moving<P2: Point, C: Body, D2: Body, In2: Basis, K2: AccelKind>(
        &self,
        v_ed: &Twist<At, Of, Wrt, In, T>,
        a_dc: &Acceleration<P2, C, D2, In2, K2, T>,
        v_dc: &Twist<At, C, Of, In, T>,
    ) -> Acceleration<At, C, Wrt, In, Spatial, T>
    where
        K: A3Kind<Spatial>,
        K2: A3Kind<Spatial>,
        P2: A1Point<At>,
        D2: A1Chain<Of>,
        In2: A1Basis<In>,
    {
        let coupling = v_ed.cross_motion(v_dc);
        Acceleration::assume_from_raw(self.coords.add(&a_dc.coords).add(coupling.as_coords()))
    }

    /// A3: the classical acceleration of the same motion, given its twist
    /// (`a_point = a_spatial + ω × v`).
    #[inline]
    pub fn to_classical(
        &self,
        v: &Twist<At, Of, Wrt, In, T>,
    ) -> Acceleration<At, Of, Wrt, In, Classical, T>
    where
        K: A3Kind<Spatial>,
    {
        Acceleration::assume_from_raw(self.coords.spatial_to_classical(v.as_coords()))
    }

    /// A3: the spatial acceleration of the same motion, given its twist.
    #[inline]
    pub fn to_spatial(
        &self,
        v: &Twist<At, Of, Wrt, In, T>,
    ) -> Acceleration<At, Of, Wrt, In, Spatial, T>
    where
        K: A3Kind<Classical>,
    {
        Acceleration::assume_from_raw(self.coords.classical_to_spatial(v.as_coords()))
    }

    /// T4 + A3: moves the point of a *classical* acceleration, which needs the angular
    /// velocity (`a' = a + α × p + ω × (ω × p)`).
    #[inline]
    pub fn change_point_with<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
        w: &AngularVelocity<Of, Wrt, In, T>,
    ) -> Acceleration<New, Of, Wrt, In, Classical, T>
    where
        K: A3Kind<Classical>,
        Old: T4Point<At>,
        In2: T4Basis<In>,
    {
        Acceleration::assume_from_raw(self.coords.shift_classical(q.as_coords(), w.as_coords()))
    }
}
