//! `Inertia(C, e, [r])`: the spatial inertia of a body about a point; and the spatial
//! momentum it gives a twist.

use super::Real;
use super::acceleration::{AccelKind, Acceleration, Spatial};
use super::assertions::Rigid;
use super::coords::{ForceCoords, InertiaCoords};
use super::macros::{relation, superposition};
use super::orientation::Orientation;
use super::pose::Pose;
use super::position::Position;
use super::relation::{InertiaTags, MotionTags};
use super::rules::{
    A3Kind, I1Basis, I1Body, I1Inertial, I1Point, I1RefBody, I2Basis, I2Point, I2Rigid, I2SumBasis,
    I2SumBody, I2SumPoint,
};
use super::tags::{Basis, Body, Frame, Net, Point};
use super::twist::Twist;
use super::wrench::Wrench;

relation! {
    /// The spatial inertia of body `Of` about point `About`, in `In`.
    ///
    /// | kindyngen | Drake | coordinates |
    /// |---|---|---|
    /// | `Inertia(of-body Of, reference-point About, as-seen-by [In])` | `M_OfAbout_In` | [`InertiaCoords`]: mass, first moment `m·c`, rotational inertia about `About` |
    ///
    /// Inertias add only about one point, in one basis, for one body (I2); a rigidly
    /// attached body is lumped in first with [`lump_into`](Self::lump_into).
    ///
    /// ```
    /// use semdyn::semantics::{Inertia, InertiaCoords, Position, World};
    /// use nalgebra::{Matrix3, Vector3};
    /// semdyn::tags! { point Com; point Joint; body Link; }
    /// let about_com = Inertia::<Link, Com, World>::assume_from_raw(InertiaCoords::from_com(
    ///     2.0, &Vector3::zeros(), &Matrix3::identity()));
    /// // Parallel axis: 1 m away along x adds m·d² = 2 about y and z.
    /// let p = Position::<Joint, Com, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    /// let about_joint: Inertia<Link, Joint, World> = about_com.change_point(&p);
    /// assert!((about_joint.as_coords().rotational[(2, 2)] - 3.0).abs() < 1e-12);
    /// ```
    Inertia [Of: Body, About: Point, In: Basis] InertiaCoords,
    Inertia(InertiaTags { of: Of::TAG, about: About::TAG, basis: In::TAG })
}

superposition!(Inertia [Of: Body => Of2: I2SumBody, About: Point => About2: I2SumPoint, In: Basis => In2: I2SumBasis]);

impl<Of: Body, About: Point, In: Basis, T: Real> Inertia<Of, About, In, T> {
    /// The mass.
    #[inline]
    pub fn mass(&self) -> T {
        self.coords.mass
    }

    /// I2: the parallel-axis shift to point `New`, given the position of `New` relative
    /// to `About` in the inertia's basis.
    #[inline]
    pub fn change_point<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
    ) -> Inertia<Of, New, In, T>
    where
        Old: I2Point<About>,
        In2: I2Basis<In>,
    {
        Inertia::assume_from_raw(self.coords.shift(q.as_coords()))
    }

    /// I2: the same inertia in basis `To` (`R·I·Rᵀ`).
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Inertia<Of, About, To, T>
    where
        From: I2Basis<In>,
    {
        Inertia::assume_from_raw(self.coords.rotate(r.as_coords()))
    }

    /// I2: re-expresses in `Dst`'s axes and shifts to `Dst`'s origin, with the pose of
    /// a frame whose origin is `About` and whose axes are `In`.
    #[inline]
    pub fn transform_by<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Inertia<Of, Dst::Origin, Dst::Axes, T>
    where
        Src::Origin: I2Point<About>,
        Src::Axes: I2Basis<In>,
    {
        Inertia::assume_from_raw(self.coords.transform(x.as_coords()))
    }

    /// [`transform_by`](Self::transform_by) by a pose whose rotation has the known
    /// zeros of `(RA, A)` (debug-checked): the same rule, the products of those zeros
    /// skipped, the same coordinates up to the sign of a zero (crate-internal: the
    /// premise is the caller's)
    /// ([`InertiaCoords::transform_sparse`](crate::semantics::InertiaCoords::transform_sparse)).
    #[inline(always)]
    pub(crate) fn transform_by_sparse<const RA: usize, const A: usize, Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Inertia<Of, Dst::Origin, Dst::Axes, T>
    where
        Src::Origin: I2Point<About>,
        Src::Axes: I2Basis<In>,
    {
        Inertia::assume_from_raw(self.coords.transform_sparse::<RA, A>(x.as_coords()))
    }

    /// I2: counts this inertia as part of body `Parent`, to which `Of` is rigidly
    /// attached (fixed-joint lumping), so that it can be added to `Parent`'s inertia.
    #[inline]
    pub fn lump_into<B0: Body, Parent: Body>(
        &self,
        _r: &Rigid<B0, Parent>,
    ) -> Inertia<Parent, About, In, T>
    where
        B0: I2Rigid<Of>,
    {
        Inertia::assume_from_raw(self.coords)
    }

    /// I1 (no inertial requirement): the spatial momentum `I·v` of `Of` moving with
    /// twist `v` at `About` in `In`.
    #[inline]
    pub fn momentum<P2: Point, B2: Body, W: Body, In2: Basis>(
        &self,
        v: &Twist<P2, B2, W, In2, T>,
    ) -> Momentum<About, Of, W, In, T>
    where
        P2: I1Point<About>,
        B2: I1Body<Of>,
        In2: I1Basis<In>,
    {
        Momentum::assume_from_raw(self.coords.apply(v.as_coords()))
    }

    /// I1: Newton–Euler, `f = I·a + v ×* (I·v)`: the net wrench on `Of` at `About` in
    /// `In`, from its twist and spatial acceleration relative to an inertial body `W`.
    #[inline]
    pub fn newton_euler<P2, B2, W, In2, P3, B3, W3, In3, K>(
        &self,
        v: &Twist<P2, B2, W, In2, T>,
        a: &Acceleration<P3, B3, W3, In3, K, T>,
    ) -> Wrench<About, Of, Net, In, T>
    where
        P2: Point + I1Point<About>,
        B2: Body + I1Body<Of>,
        W: Body + I1Inertial,
        In2: Basis + I1Basis<In>,
        P3: Point + I1Point<About>,
        B3: Body + I1Body<Of>,
        W3: Body + I1RefBody<W>,
        In3: Basis + I1Basis<In>,
        K: AccelKind + A3Kind<Spatial>,
    {
        let inertial = self.coords.apply(a.as_coords());
        let gyroscopic = v.as_coords().cross_force(&self.coords.apply(v.as_coords()));
        Wrench::assume_from_raw(inertial.add(&gyroscopic))
    }

    /// I1 for a body momentarily at rest (zero twist relative to the inertial body
    /// `W`): Newton–Euler without its gyroscopic term, `f = I·a`. The caller states
    /// that the body is at rest: gravity at `q̇ = 0` (the body accelerating only by
    /// the `−g` of the base) and the mass-matrix columns (a composite accelerated
    /// from rest) need no twist, and [`newton_euler`](Self::newton_euler) with a zero
    /// twist computes the same wrench with a product of zeros more.
    ///
    /// ```
    /// use semdyn::semantics::{Acceleration, Inertia, InertiaCoords, MotionCoords, Twist, World};
    /// use nalgebra::{Matrix3, Vector3};
    /// semdyn::tags! { link Link; }
    /// let i = Inertia::<Link, Link, Link>::assume_from_raw(InertiaCoords::from_com(
    ///     2.0, &Vector3::new(0.1, 0.0, 0.0), &Matrix3::identity()));
    /// let a = Acceleration::<Link, Link, World, Link>::assume_from_raw(MotionCoords {
    ///     angular: Vector3::new(0.0, 0.0, 1.0),
    ///     linear: Vector3::new(0.0, 0.0, 9.81),
    /// });
    /// let at_rest = Twist::<Link, Link, World, Link>::assume_from_raw(MotionCoords::zero());
    /// assert_eq!(i.newton_euler_at_rest(&a), i.newton_euler(&at_rest, &a));
    /// ```
    #[inline]
    pub fn newton_euler_at_rest<P3, B3, W3, In3, K>(
        &self,
        a: &Acceleration<P3, B3, W3, In3, K, T>,
    ) -> Wrench<About, Of, Net, In, T>
    where
        P3: Point + I1Point<About>,
        B3: Body + I1Body<Of>,
        W3: Body + I1Inertial,
        In3: Basis + I1Basis<In>,
        K: AccelKind + A3Kind<Spatial>,
    {
        Wrench::assume_from_raw(self.coords.apply(a.as_coords()))
    }

    /// I1 (no inertial requirement): the kinetic energy `½ v·(I·v)` of `Of` moving with
    /// twist `v`.
    #[inline]
    pub fn kinetic_energy<P2: Point, B2: Body, W: Body, In2: Basis>(
        &self,
        v: &Twist<P2, B2, W, In2, T>,
    ) -> T
    where
        P2: I1Point<About>,
        B2: I1Body<Of>,
        In2: I1Basis<In>,
    {
        let half = T::one() / (T::one() + T::one());
        v.as_coords().dot(&self.coords.apply(v.as_coords())) * half
    }
}

relation! {
    /// The spatial momentum `I·v` of body `Of` moving relative to `Wrt`, about `At`, in
    /// `In`: a force-like vector (angular momentum about `At`, linear momentum).
    ///
    /// | De Laet | Drake | coordinates |
    /// |---|---|---|
    /// | `Inertia(Of, At, [In])·Twist(At\|Of, Wrt, [In])` | `L_WrtOf_In` (about `At`) | [`ForceCoords`]: `moment` = angular momentum, `force` = linear momentum |
    ///
    /// Produced by [`Inertia::momentum`], consumed by [`Twist::cross_force`].
    Momentum [At: Point, Of: Body, Wrt: Body, In: Basis] ForceCoords,
    Momentum(MotionTags { at: At::TAG, of: Of::TAG, wrt: Wrt::TAG, basis: In::TAG })
}
