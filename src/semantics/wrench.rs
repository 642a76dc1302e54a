//! `Wrench(e|C by S, [r])` and its projections: the moment and the force.

use nalgebra::Vector3;

use super::Real;
use super::coords::ForceCoords;
use super::macros::{relation, superposition};
use super::orientation::Orientation;
use super::pose::Pose;
use super::position::Position;
use super::relation::{ForceTags, WrenchTags};
use super::rules::{
    F1Basis, F1Body, F1Point, F1Source, F2Basis, F2Point, F3Basis, F3Point, F5Body,
};
use super::tags::{Basis, Body, Frame, Net, Point, Source};

relation! {
    /// The wrench exerted by `By` on body `On`, with moments about point `At`, in `In`.
    ///
    /// | De Laet / kindyngen | Drake | coordinates |
    /// |---|---|---|
    /// | `Wrench(At\|On by By, [In])` (acts-on, reference-point, as-seen-by) | `F_OnAt_In` | [`ForceCoords`]: `moment` about `At`, `force` |
    ///
    /// `By` is a [`Body`] or [`Net`] (the resultant); [`NetWrench`] is the common case.
    /// Forces transform as the dual of motions (F3): `transform_by` with the same pose
    /// as for twists, and power is invariant. `+` only adds identical tags (F1); there
    /// is no `Neg`: the equal and opposite wrench is [`reaction`](Self::reaction) (F5).
    ///
    /// ```
    /// use semdyn::semantics::{ForceCoords, NetWrench, Position, World};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { point Com; point Joint; body Link; }
    /// // Gravity on a 1 kg link at its centre of mass ...
    /// let w_com = NetWrench::<Com, Link, World>::assume_from_raw(ForceCoords {
    ///     moment: Vector3::zeros(),
    ///     force: Vector3::new(0.0, 0.0, -9.81),
    /// });
    /// // ... seen about a joint 0.5 m away along -x: 9.81·0.5 N·m about +y (F2).
    /// let p_com_joint = Position::<Joint, Com, World>::assume_from_raw(Vector3::new(-0.5, 0.0, 0.0));
    /// let w_joint = w_com.change_point(&p_com_joint);
    /// assert!((w_joint.as_coords().moment.y - 9.81 * 0.5).abs() < 1e-12);
    /// ```
    Wrench [At: Point, On: Body, By: Source, In: Basis] ForceCoords,
    Wrench(WrenchTags { at: At::TAG, on: On::TAG, by: By::SOURCE, basis: In::TAG })
}

/// The resultant wrench on `On` at `At` in `In`: `Wrench<At, On, Net, In>`.
pub type NetWrench<At, On, In, T = f64> = Wrench<At, On, Net, In, T>;

superposition!(Wrench [At: Point => At2: F1Point, On: Body => On2: F1Body, By: Source => By2: F1Source, In: Basis => In2: F1Basis]);

impl<At: Point, On: Body, By: Source, In: Basis, T: Real> Wrench<At, On, By, In, T> {
    /// No force, no moment.
    #[inline]
    pub fn zero() -> Self {
        Self::assume_from_raw(ForceCoords::zero())
    }

    /// F1: assembles a wrench from its moment and its force, which act on the same body,
    /// by the same source, in the same basis.
    #[inline]
    pub fn from_parts<On2: Body, By2: Source, In2: Basis>(
        moment: &Moment<At, On, By, In, T>,
        force: &Force<On2, By2, In2, T>,
    ) -> Self
    where
        On2: F1Body<On>,
        By2: F1Source<By>,
        In2: F1Basis<In>,
    {
        Self::assume_from_raw(ForceCoords {
            moment: *moment.as_coords(),
            force: *force.as_coords(),
        })
    }

    /// The moment about `At`.
    #[inline]
    pub fn moment(&self) -> Moment<At, On, By, In, T> {
        Moment::assume_from_raw(self.coords.moment)
    }

    /// The force (independent of the reference point).
    #[inline]
    pub fn force(&self) -> Force<On, By, In, T> {
        Force::assume_from_raw(self.coords.force)
    }

    /// F2: the same wrench about point `New`, given the position of `New` relative to
    /// `At` in the wrench's basis (`n' = n − p × f`).
    #[inline]
    pub fn change_point<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
    ) -> Wrench<New, On, By, In, T>
    where
        Old: F2Point<At>,
        In2: F2Basis<In>,
    {
        Wrench::assume_from_raw(self.coords.shift(q.as_coords()))
    }

    /// F3: the same wrench in basis `To`, given the orientation of `In` relative to `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Wrench<At, On, By, To, T>
    where
        From: F3Basis<In>,
    {
        Wrench::assume_from_raw(self.coords.rotate(r.as_coords()))
    }

    /// F3: the dual (force) Plücker transform: with the pose of a frame whose origin is
    /// `At` and whose axes are `In`, the wrench about `Dst`'s origin in `Dst`'s axes
    /// (`f' = Rf`, `n' = Rn + p × f'`; Featherstone's `Xᵀ` in the backward pass).
    #[inline]
    pub fn transform_by<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Wrench<Dst::Origin, On, By, Dst::Axes, T>
    where
        Src::Origin: F3Point<At>,
        Src::Axes: F3Basis<In>,
    {
        Wrench::assume_from_raw(self.coords.transform(x.as_coords()))
    }

    /// [`transform_by`](Self::transform_by) by a pose whose rotation has the known
    /// zeros of `(RA, A)` (debug-checked): the same rule, the products of those zeros
    /// skipped, the same coordinates up to the sign of a zero (crate-internal: the
    /// premise is the caller's)
    /// ([`ForceCoords::transform_sparse`](crate::semantics::ForceCoords::transform_sparse)).
    #[inline(always)]
    pub(crate) fn transform_by_sparse<const RA: usize, const A: usize, Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Wrench<Dst::Origin, On, By, Dst::Axes, T>
    where
        Src::Origin: F3Point<At>,
        Src::Axes: F3Basis<In>,
    {
        Wrench::assume_from_raw(self.coords.transform_sparse::<RA, A>(x.as_coords()))
    }

    /// F5: the equal and opposite wrench, exerted by `On` on `By`. Only a wrench
    /// exerted by a body has one.
    #[inline]
    pub fn reaction(&self) -> Wrench<At, By, On, In, T>
    where
        By: F5Body,
    {
        Wrench::assume_from_raw(self.coords.neg())
    }

    /// F1: this wrench as a contribution to the resultant on `On` (relabels the source
    /// as [`Net`]); the sum of all contributions is the resultant.
    #[inline]
    pub fn into_net(&self) -> Wrench<At, On, Net, In, T> {
        Wrench::assume_from_raw(self.coords)
    }
}

relation! {
    /// The moment part of a wrench: the moment about `At` of what `By` exerts on `On`.
    ///
    /// | De Laet / kindyngen | Drake | coordinates |
    /// |---|---|---|
    /// | `Torque(At\|On by By, [In])` | `τ_OnAt_In` | `Vector3` |
    Moment [At: Point, On: Body, By: Source, In: Basis] Vector3,
    Moment(WrenchTags { at: At::TAG, on: On::TAG, by: By::SOURCE, basis: In::TAG })
}

superposition!(Moment [At: Point => At2: F1Point, On: Body => On2: F1Body, By: Source => By2: F1Source, In: Basis => In2: F1Basis]);

impl<At: Point, On: Body, By: Source, In: Basis, T: Real> Moment<At, On, By, In, T> {
    /// F3: the same moment in basis `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Moment<At, On, By, To, T>
    where
        From: F3Basis<In>,
    {
        Moment::assume_from_raw(r.as_coords() * self.coords)
    }
}

relation! {
    /// The force part of a wrench: the force `By` exerts on `On` (no reference point).
    ///
    /// | De Laet / kindyngen | Drake | coordinates |
    /// |---|---|---|
    /// | `Force(On by By, [In])` | `f_On_In` | `Vector3` |
    Force [On: Body, By: Source, In: Basis] Vector3,
    Force(ForceTags { on: On::TAG, by: By::SOURCE, basis: In::TAG })
}

superposition!(Force [On: Body => On2: F1Body, By: Source => By2: F1Source, In: Basis => In2: F1Basis]);

impl<On: Body, By: Source, In: Basis, T: Real> Force<On, By, In, T> {
    /// F3: the same force in basis `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Force<On, By, To, T>
    where
        From: F3Basis<In>,
    {
        Force::assume_from_raw(r.as_coords() * self.coords)
    }
}
