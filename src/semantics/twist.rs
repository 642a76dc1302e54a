//! `Twist(e|C, D, [r])` and its projections: the point velocity (linear part) and the
//! angular velocity (angular part).

use nalgebra::Vector3;

use super::Real;
use super::acceleration::{Acceleration, Spatial};
use super::assertions::Rigid;
use super::coords::MotionCoords;
use super::inertia::Momentum;
use super::macros::{relation, superposition};
use super::orientation::Orientation;
use super::pose::Pose;
use super::position::Position;
use super::relation::{AngularTags, MotionTags};
use super::rules::{
    A1Chain, F4Basis, F4Body, F4Inertial, F4Point, T2Basis, T2Chain, T2Point, T3Basis, T3Body,
    T3RefBody, T4Basis, T4Point, T5Basis, T5Point, T6Of, T6Wrt, T7Basis, T7Body, T7Point,
    T7RefBody, T8Basis, T8Body, T8Point, T8RefBody, V2Basis, V2Chain, V2Point, W2Basis, W2Chain,
};
use super::tags::{Basis, Body, Frame, Net, Point, Source};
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

superposition!(Twist [At: Point => At2: T7Point, Of: Body => Of2: T7Body, Wrt: Body => Wrt2: T7RefBody, In: Basis => In2: T7Basis]);

impl<At: Point, B: Body, In: Basis, T: Real> Twist<At, B, B, In, T> {
    /// The twist of a body relative to itself: zero.
    #[inline]
    pub fn zero() -> Self {
        Self::assume_from_raw(MotionCoords::zero())
    }
}

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> Twist<At, Of, Wrt, In, T> {
    /// T3: assembles a twist from the point velocity and the angular velocity of one
    /// body relative to one reference, in one basis. The point velocity (which carries
    /// every tag) comes first, as in KDL's `Twist(vel, rot)`.
    #[inline]
    pub fn from_parts<Of2: Body, Wrt2: Body, In2: Basis>(
        linear: &PointVelocity<At, Of, Wrt, In, T>,
        angular: &AngularVelocity<Of2, Wrt2, In2, T>,
    ) -> Self
    where
        Of2: T3Body<Of>,
        Wrt2: T3RefBody<Wrt>,
        In2: T3Basis<In>,
    {
        Self::assume_from_raw(MotionCoords {
            angular: *angular.as_coords(),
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
    pub fn compose<P2: Point, C: Body, D2: Body, In2: Basis>(
        &self,
        rhs: &Twist<P2, C, D2, In2, T>,
    ) -> Twist<At, C, Wrt, In, T>
    where
        P2: T2Point<At>,
        D2: T2Chain<Of>,
        In2: T2Basis<In>,
    {
        Twist::assume_from_raw(self.coords.add(&rhs.coords))
    }

    /// T4: the same motion seen at point `New`, given the position of `New` relative to
    /// `At` in the twist's basis (`v' = v + ω × p`).
    #[inline]
    pub fn change_point<New: Point, Old: Point, In2: Basis>(
        &self,
        q: &Position<New, Old, In2, T>,
    ) -> Twist<New, Of, Wrt, In, T>
    where
        Old: T4Point<At>,
        In2: T4Basis<In>,
    {
        Twist::assume_from_raw(self.coords.shift(q.as_coords()))
    }

    /// T5: the same twist in basis `To`, given the orientation of `In` relative to `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> Twist<At, Of, Wrt, To, T>
    where
        From: T5Basis<In>,
    {
        Twist::assume_from_raw(self.coords.rotate(r.as_coords()))
    }

    /// T5: the Plücker motion transform (KDL `Frame*Twist`, Featherstone `X`): with the
    /// pose of a frame whose origin is `At` and whose axes are `In`, the twist at
    /// `Dst`'s origin in `Dst`'s axes. Point and basis change together.
    #[inline]
    pub fn transform_by<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Src, Dst, T>,
    ) -> Twist<Dst::Origin, Of, Wrt, Dst::Axes, T>
    where
        Src::Origin: T5Point<At>,
        Src::Axes: T5Basis<In>,
    {
        Twist::assume_from_raw(self.coords.transform(x.as_coords()))
    }

    /// T5 by the inverse of a pose: what [`transform_by`](Self::transform_by) gives for
    /// `x.inverse()`, for `x` the pose of `Dst` in `Src`, without forming the inverse.
    #[inline]
    pub fn transform_by_inverse<Src: Frame, Dst: Frame>(
        &self,
        x: &Pose<Dst, Src, T>,
    ) -> Twist<Dst::Origin, Of, Wrt, Dst::Axes, T>
    where
        Src::Origin: T5Point<At>,
        Src::Axes: T5Basis<In>,
    {
        Twist::assume_from_raw(self.coords.transform_inverse(x.as_coords()))
    }

    /// T6: relabels the reference body `Wrt` as `New`, rigidly attached to it.
    #[inline]
    pub fn rebase_rigid<W0: Body, New: Body>(
        &self,
        _r: &Rigid<W0, New>,
    ) -> Twist<At, Of, New, In, T>
    where
        W0: T6Wrt<Wrt>,
    {
        Twist::assume_from_raw(self.coords)
    }

    /// T6: relabels the body `Of` as `New`, rigidly attached to it.
    #[inline]
    pub fn rebody_rigid<B0: Body, New: Body>(
        &self,
        _r: &Rigid<B0, New>,
    ) -> Twist<At, New, Wrt, In, T>
    where
        B0: T6Of<Of>,
    {
        Twist::assume_from_raw(self.coords)
    }

    /// T8, A1: the motion cross product `V_ED ×ₘ V_DC`, the coupling term of
    /// acceleration composition: a [`Term`] of `A(C wrt E)`, not the acceleration.
    ///
    /// Chain form only. Featherstone's `v_i × v_J` (with `v_i = V_EC`, `v_J = V_DC`) is
    /// the same number: `v_i × v_J = v_p × v_J` because `v_J × v_J = 0`.
    #[inline]
    pub fn cross_motion<P2: Point, C: Body, D2: Body, In2: Basis>(
        &self,
        rhs: &Twist<P2, C, D2, In2, T>,
    ) -> Term<Acceleration<At, C, Wrt, In, Spatial, T>>
    where
        P2: T8Point<At>,
        In2: T8Basis<In>,
        D2: A1Chain<Of>,
    {
        Term::new(Acceleration::assume_from_raw(
            self.coords.cross_motion(&rhs.coords),
        ))
    }

    /// T8: the force cross product `v ×* h` of this twist with the momentum of the same
    /// motion: the gyroscopic term of Newton–Euler, a [`Term`] of the net wrench on `Of`
    /// at `At`.
    #[inline]
    pub fn cross_force<P2: Point, B2: Body, W2: Body, In2: Basis>(
        &self,
        h: &Momentum<P2, B2, W2, In2, T>,
    ) -> Term<Wrench<At, Of, Net, In, T>>
    where
        P2: T8Point<At>,
        In2: T8Basis<In>,
        B2: T8Body<Of>,
        W2: T8RefBody<Wrt>,
    {
        Term::new(Wrench::assume_from_raw(
            self.coords.cross_force(h.as_coords()),
        ))
    }

    /// F4: the duality pairing `twist · wrench` with a wrench on the same body, at the
    /// same point, in the same basis (e.g. the joint torque `Sᵀf`). Frame-independent.
    #[inline]
    pub fn dot<P2: Point, B2: Body, S: Source, In2: Basis>(
        &self,
        w: &Wrench<P2, B2, S, In2, T>,
    ) -> T
    where
        P2: F4Point<At>,
        In2: F4Basis<In>,
        B2: F4Body<Of>,
    {
        self.coords.dot(w.as_coords())
    }

    /// F4: the power of a wrench on `Of` moving with this twist, which must be relative
    /// to an inertial body.
    #[inline]
    pub fn power<P2: Point, B2: Body, S: Source, In2: Basis>(
        &self,
        w: &Wrench<P2, B2, S, In2, T>,
    ) -> T
    where
        P2: F4Point<At>,
        In2: F4Basis<In>,
        B2: F4Body<Of>,
        Wrt: F4Inertial,
    {
        self.coords.dot(w.as_coords())
    }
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

superposition!(PointVelocity [At: Point => At2: T7Point, Of: Body => Of2: T7Body, Wrt: Body => Wrt2: T7RefBody, In: Basis => In2: T7Basis]);

impl<At: Point, Of: Body, Wrt: Body, In: Basis, T: Real> PointVelocity<At, Of, Wrt, In, T> {
    /// V1: the velocity of the same point, now taken as fixed on `Wrt`, relative to `Of`.
    #[inline]
    pub fn inverse(&self) -> PointVelocity<At, Wrt, Of, In, T> {
        PointVelocity::assume_from_raw(-self.coords)
    }

    /// V2: `v_ED.compose(v_DC) = v_EC` for one point, in one basis.
    #[inline]
    pub fn compose<P2: Point, C: Body, D2: Body, In2: Basis>(
        &self,
        rhs: &PointVelocity<P2, C, D2, In2, T>,
    ) -> PointVelocity<At, C, Wrt, In, T>
    where
        P2: V2Point<At>,
        D2: V2Chain<Of>,
        In2: V2Basis<In>,
    {
        PointVelocity::assume_from_raw(self.coords + rhs.coords)
    }

    /// T5: the same velocity in basis `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> PointVelocity<At, Of, Wrt, To, T>
    where
        From: T5Basis<In>,
    {
        PointVelocity::assume_from_raw(r.as_coords() * self.coords)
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

superposition!(AngularVelocity [Of: Body => Of2: T7Body, Wrt: Body => Wrt2: T7RefBody, In: Basis => In2: T7Basis]);

impl<Of: Body, Wrt: Body, In: Basis, T: Real> AngularVelocity<Of, Wrt, In, T> {
    /// W1: the angular velocity of `Wrt` relative to `Of`.
    #[inline]
    pub fn inverse(&self) -> AngularVelocity<Wrt, Of, In, T> {
        AngularVelocity::assume_from_raw(-self.coords)
    }

    /// W2: `w_ED.compose(w_DC) = w_EC`, in one basis.
    #[inline]
    pub fn compose<C: Body, D2: Body, In2: Basis>(
        &self,
        rhs: &AngularVelocity<C, D2, In2, T>,
    ) -> AngularVelocity<C, Wrt, In, T>
    where
        D2: W2Chain<Of>,
        In2: W2Basis<In>,
    {
        AngularVelocity::assume_from_raw(self.coords + rhs.coords)
    }

    /// T5: the same angular velocity in basis `To`.
    #[inline]
    pub fn express_in<From: Basis, To: Basis>(
        &self,
        r: &Orientation<From, To, T>,
    ) -> AngularVelocity<Of, Wrt, To, T>
    where
        From: T5Basis<In>,
    {
        AngularVelocity::assume_from_raw(r.as_coords() * self.coords)
    }
}
