//! [`DynTwist`], [`DynPointVelocity`], [`DynAngularVelocity`]: the checked twins of the
//! twist and its projections.

use nalgebra::Vector3;

use super::error::{Op, SemanticError, ensure, ensure_chain, ensure_inertial};
use super::macros::{
    dyn_point_and_basis_changes, dyn_relation, dyn_superposition, dyn_vector_express_in,
};
use super::{DynAcceleration, DynMomentum, DynRigid, DynWrench};
use crate::semantics::Term;
use crate::semantics::rules::checks;
use crate::semantics::{
    AccelKindId, AccelerationTags, AngularTags, MotionCoords, MotionTags, Real, SourceId,
    WrenchTags,
};

dyn_relation! {
    /// `Twist(at|of, wrt, [basis])` with runtime tags; see
    /// [`Twist`](crate::semantics::Twist) for the semantics of each operation.
    ///
    /// ```
    /// use semdyn::checked::{DynTwist, Names};
    /// use semdyn::semantics::{MotionCoords, MotionTags, RuleId};
    /// let mut n = Names::new();
    /// let (world, tool, link1, base) = (n.basis("world")?, n.body("tool")?, n.body("link1")?, n.body("base")?);
    /// let (ee, wrist) = (n.point("ee")?, n.point("wrist")?);
    /// let v_link1_tool: DynTwist = DynTwist::assume_from_raw(
    ///     MotionTags { at: ee, of: tool, wrt: link1, basis: world }, MotionCoords::zero());
    /// let v_base_link1: DynTwist = DynTwist::assume_from_raw(
    ///     MotionTags { at: wrist, of: link1, wrt: base, basis: world }, MotionCoords::zero());
    /// let err = v_base_link1.compose(&v_link1_tool).unwrap_err();
    /// assert_eq!(err.rule(), RuleId::T2);
    /// assert_eq!(err.to_string(), "T2: cannot compose Twist(wrist|link1, base, [world]) with \
    ///     Twist(ee|tool, link1, [world]): velocity reference points differ (wrist != ee)");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    DynTwist, MotionTags, MotionCoords, Twist, T1Negation
}

dyn_point_and_basis_changes!(
    DynTwist, MotionTags { point: at, basis: basis },
    change_point: "T4: the same motion at another point." [T4Point, T4Basis],
    express_in: "T5: the same twist in the rotation's reference basis." [T5Basis],
    transform_by: "T5: the Plücker motion transform." [T5Point, T5Basis],
);

dyn_superposition!(DynTwist {
    T7Point: at,
    T7Body: of,
    T7RefBody: wrt,
    T7Basis: basis
});

impl<T: Real> DynTwist<T> {
    /// T3: assembles a twist from its linear (point velocity) and angular parts.
    pub fn from_parts(
        linear: &DynPointVelocity<T>,
        angular: &DynAngularVelocity<T>,
    ) -> Result<DynTwist<T>, SemanticError> {
        let (a, l) = (angular.tags, linear.tags);
        ensure(&checks::T3Body, Op::FromParts, l.of, a.of, linear, angular)?;
        ensure(
            &checks::T3RefBody,
            Op::FromParts,
            l.wrt,
            a.wrt,
            linear,
            angular,
        )?;
        ensure(
            &checks::T3Basis,
            Op::FromParts,
            l.basis,
            a.basis,
            linear,
            angular,
        )?;
        Ok(DynTwist::assume_from_raw(
            l,
            MotionCoords {
                angular: angular.coords,
                linear: linear.coords,
            },
        ))
    }

    /// The angular velocity part.
    #[inline]
    pub fn angular(&self) -> DynAngularVelocity<T> {
        let t = self.tags;
        DynAngularVelocity::assume_from_raw(
            AngularTags {
                of: t.of,
                wrt: t.wrt,
                basis: t.basis,
            },
            self.coords.angular,
        )
    }

    /// The linear part.
    #[inline]
    pub fn linear(&self) -> DynPointVelocity<T> {
        DynPointVelocity::assume_from_raw(self.tags, self.coords.linear)
    }

    /// T1: the twist of `wrt` relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynTwist<T> {
        DynTwist::assume_from_raw(
            MotionTags {
                of: self.tags.wrt,
                wrt: self.tags.of,
                ..self.tags
            },
            self.coords.neg(),
        )
    }

    /// T2: `V_ED.compose(V_DC) = V_EC`.
    #[inline]
    pub fn compose(&self, rhs: &DynTwist<T>) -> Result<DynTwist<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure(&checks::T2Point, Op::Compose, l.at, r.at, self, rhs)?;
        ensure_chain(
            &checks::T2Chain,
            Op::Compose,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            rhs,
        )?;
        ensure(&checks::T2Basis, Op::Compose, l.basis, r.basis, self, rhs)?;
        Ok(self.compose_kernel(rhs))
    }

    /// [`compose`](Self::compose) without the checks.
    #[inline]
    fn compose_kernel(&self, rhs: &DynTwist<T>) -> DynTwist<T> {
        DynTwist::assume_from_raw(
            MotionTags {
                of: rhs.tags.of,
                ..self.tags
            },
            self.coords.add(&rhs.coords),
        )
    }

    /// T6: relabels the reference body as a body rigidly attached to it.
    #[inline]
    pub fn rebase_rigid(&self, r: &DynRigid) -> Result<DynTwist<T>, SemanticError> {
        ensure(
            &checks::T6Wrt,
            Op::RebaseRigid,
            self.tags.wrt,
            r.tags().a,
            self,
            r,
        )?;
        Ok(DynTwist::assume_from_raw(
            MotionTags {
                wrt: r.tags().b,
                ..self.tags
            },
            self.coords,
        ))
    }

    /// T6: relabels the body as a body rigidly attached to it.
    #[inline]
    pub fn rebody_rigid(&self, r: &DynRigid) -> Result<DynTwist<T>, SemanticError> {
        ensure(
            &checks::T6Of,
            Op::RebodyRigid,
            self.tags.of,
            r.tags().a,
            self,
            r,
        )?;
        Ok(DynTwist::assume_from_raw(
            MotionTags {
                of: r.tags().b,
                ..self.tags
            },
            self.coords,
        ))
    }

    /// T8, A1: the motion cross product `V_ED ×ₘ V_DC`, a term of `A(C wrt E)`.
    #[inline]
    pub fn cross_motion(
        &self,
        rhs: &DynTwist<T>,
    ) -> Result<Term<DynAcceleration<T>>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure(&checks::T8Point, Op::CrossMotion, l.at, r.at, self, rhs)?;
        ensure(
            &checks::T8Basis,
            Op::CrossMotion,
            l.basis,
            r.basis,
            self,
            rhs,
        )?;
        // Not a composition: a failed chain is A1's, never the order rule P4.
        ensure(&checks::A1Chain, Op::CrossMotion, l.of, r.wrt, self, rhs)?;
        Ok(self.cross_motion_kernel(rhs))
    }

    /// [`cross_motion`](Self::cross_motion) without the checks.
    #[inline]
    fn cross_motion_kernel(&self, rhs: &DynTwist<T>) -> Term<DynAcceleration<T>> {
        Term::new(DynAcceleration::assume_from_raw(
            AccelerationTags {
                motion: MotionTags {
                    of: rhs.tags.of,
                    ..self.tags
                },
                kind: AccelKindId::Spatial,
            },
            self.coords.cross_motion(&rhs.coords),
        ))
    }

    /// T8: the force cross product `v ×* h` with the momentum of the same motion, a
    /// term of the net wrench.
    #[inline]
    pub fn cross_force(&self, h: &DynMomentum<T>) -> Result<Term<DynWrench<T>>, SemanticError> {
        let (l, r) = (self.tags, h.tags());
        ensure(&checks::T8Point, Op::CrossForce, l.at, r.at, self, h)?;
        ensure(&checks::T8Basis, Op::CrossForce, l.basis, r.basis, self, h)?;
        ensure(&checks::T8Body, Op::CrossForce, l.of, r.of, self, h)?;
        ensure(&checks::T8RefBody, Op::CrossForce, l.wrt, r.wrt, self, h)?;
        Ok(self.cross_force_kernel(h))
    }

    /// [`cross_force`](Self::cross_force) without the checks.
    #[inline]
    fn cross_force_kernel(&self, h: &DynMomentum<T>) -> Term<DynWrench<T>> {
        let t = self.tags;
        Term::new(DynWrench::assume_from_raw(
            WrenchTags {
                at: t.at,
                on: t.of,
                by: SourceId::NET,
                basis: t.basis,
            },
            self.coords.cross_force(h.as_coords()),
        ))
    }

    /// F4: the duality pairing with a wrench on the same body, at the same point.
    #[inline]
    pub fn dot(&self, w: &DynWrench<T>) -> Result<T, SemanticError> {
        self.check_pairing(Op::Dot, w)?;
        Ok(self.coords.dot(w.as_coords()))
    }

    /// F4: the power of a wrench; the twist must be relative to an inertial body.
    #[inline]
    pub fn power(&self, w: &DynWrench<T>) -> Result<T, SemanticError> {
        self.check_pairing(Op::Power, w)?;
        ensure_inertial(&checks::F4Inertial, Op::Power, self.tags.wrt, self, w)?;
        Ok(self.coords.dot(w.as_coords()))
    }

    fn check_pairing(&self, op: Op, w: &DynWrench<T>) -> Result<(), SemanticError> {
        let (l, r) = (self.tags, w.tags());
        ensure(&checks::F4Point, op, l.at, r.at, self, w)?;
        ensure(&checks::F4Basis, op, l.basis, r.basis, self, w)?;
        ensure(&checks::F4Body, op, l.of, r.on, self, w)
    }
}

dyn_relation! {
    /// `PointVelocity(at|of, wrt, [basis])` with runtime tags; see
    /// [`PointVelocity`](crate::semantics::PointVelocity).
    DynPointVelocity, MotionTags, Vector3, PointVelocity, T1Negation
}

dyn_vector_express_in!(
    DynPointVelocity,
    MotionTags,
    T5Basis,
    "T5: the same velocity in the rotation's reference basis."
);

dyn_superposition!(DynPointVelocity {
    T7Point: at,
    T7Body: of,
    T7RefBody: wrt,
    T7Basis: basis
});

impl<T: Real> DynPointVelocity<T> {
    /// V1: the velocity of the same point, now taken as fixed on `wrt`, relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynPointVelocity<T> {
        DynPointVelocity::assume_from_raw(
            MotionTags {
                of: self.tags.wrt,
                wrt: self.tags.of,
                ..self.tags
            },
            -self.coords,
        )
    }

    /// V2: `v_ED.compose(v_DC) = v_EC`.
    #[inline]
    pub fn compose(&self, rhs: &DynPointVelocity<T>) -> Result<DynPointVelocity<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure(&checks::V2Point, Op::Compose, l.at, r.at, self, rhs)?;
        ensure_chain(
            &checks::V2Chain,
            Op::Compose,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            rhs,
        )?;
        ensure(&checks::V2Basis, Op::Compose, l.basis, r.basis, self, rhs)?;
        Ok(DynPointVelocity::assume_from_raw(
            MotionTags { of: r.of, ..l },
            self.coords + rhs.coords,
        ))
    }
}

dyn_relation! {
    /// `AngularVelocity(of, wrt, [basis])` with runtime tags; see
    /// [`AngularVelocity`](crate::semantics::AngularVelocity).
    DynAngularVelocity, AngularTags, Vector3, AngularVelocity, T1Negation
}

dyn_vector_express_in!(
    DynAngularVelocity,
    AngularTags,
    T5Basis,
    "T5: the same angular velocity in the rotation's reference basis."
);

dyn_superposition!(DynAngularVelocity {
    T7Body: of,
    T7RefBody: wrt,
    T7Basis: basis
});

impl<T: Real> DynAngularVelocity<T> {
    /// W1: the angular velocity of `wrt` relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynAngularVelocity<T> {
        DynAngularVelocity::assume_from_raw(
            AngularTags {
                of: self.tags.wrt,
                wrt: self.tags.of,
                basis: self.tags.basis,
            },
            -self.coords,
        )
    }

    /// W2: `w_ED.compose(w_DC) = w_EC`.
    #[inline]
    pub fn compose(
        &self,
        rhs: &DynAngularVelocity<T>,
    ) -> Result<DynAngularVelocity<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure_chain(
            &checks::W2Chain,
            Op::Compose,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            rhs,
        )?;
        ensure(&checks::W2Basis, Op::Compose, l.basis, r.basis, self, rhs)?;
        Ok(DynAngularVelocity::assume_from_raw(
            AngularTags { of: r.of, ..l },
            self.coords + rhs.coords,
        ))
    }
}
