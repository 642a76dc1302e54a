//! [`DynInertia`], [`DynMomentum`]: the checked twins of inertia and momentum.

use super::error::{Op, SemanticError, ensure, ensure_inertial, ensure_kind};
use super::macros::{dyn_point_and_basis_changes, dyn_relation, dyn_superposition};
use super::{DynAcceleration, DynRigid, DynTwist, DynWrench};
use crate::semantics::rules::checks;
use crate::semantics::{
    AccelKindId, ForceCoords, InertiaCoords, InertiaTags, MotionTags, Real, SourceId, WrenchTags,
};

dyn_relation! {
    /// `Inertia(of, about, [basis])` with runtime tags; see
    /// [`Inertia`](crate::semantics::Inertia).
    DynInertia, InertiaTags, InertiaCoords, Inertia, I2Negation
}

dyn_point_and_basis_changes!(
    DynInertia, InertiaTags { point: about, basis: basis },
    change_point: "I2: the parallel-axis shift to another point." [I2Point, I2Basis],
    express_in: "I2: the same inertia in the rotation's reference basis (`R·I·Rᵀ`)." [I2Basis],
    transform_by: "I2: re-expresses and shifts with a pose." [I2Point, I2Basis],
);

dyn_superposition!(DynInertia {
    I2SumBody: of,
    I2SumPoint: about,
    I2SumBasis: basis
});

impl<T: Real> DynInertia<T> {
    /// The mass.
    #[inline]
    pub fn mass(&self) -> T {
        self.coords.mass
    }

    /// I2: counts this inertia as part of the body it is rigidly attached to.
    #[inline]
    pub fn lump_into(&self, r: &DynRigid) -> Result<DynInertia<T>, SemanticError> {
        ensure(
            &checks::I2Rigid,
            Op::LumpInto,
            self.tags.of,
            r.tags().a,
            self,
            r,
        )?;
        Ok(DynInertia::assume_from_raw(
            InertiaTags {
                of: r.tags().b,
                ..self.tags
            },
            self.coords,
        ))
    }

    fn check_motion(
        &self,
        op: Op,
        v: &MotionTags,
        rhs: &dyn super::error::Describe,
    ) -> Result<(), SemanticError> {
        ensure(&checks::I1Point, op, self.tags.about, v.at, self, rhs)?;
        ensure(&checks::I1Body, op, self.tags.of, v.of, self, rhs)?;
        ensure(&checks::I1Basis, op, self.tags.basis, v.basis, self, rhs)
    }

    /// I1 (no inertial requirement): the spatial momentum `I·v`.
    #[inline]
    pub fn momentum(&self, v: &DynTwist<T>) -> Result<DynMomentum<T>, SemanticError> {
        self.check_motion(Op::Momentum, &v.tags(), v)?;
        let t = v.tags();
        Ok(DynMomentum::assume_from_raw(
            MotionTags {
                at: self.tags.about,
                of: self.tags.of,
                wrt: t.wrt,
                basis: self.tags.basis,
            },
            self.coords.apply(v.as_coords()),
        ))
    }

    /// I1: Newton–Euler, `f = I·a + v ×* (I·v)`, relative to an inertial body.
    pub fn newton_euler(
        &self,
        v: &DynTwist<T>,
        a: &DynAcceleration<T>,
    ) -> Result<DynWrench<T>, SemanticError> {
        let (vt, at) = (v.tags(), a.tags());
        self.check_motion(Op::NewtonEuler, &vt, v)?;
        ensure_inertial(&checks::I1Inertial, Op::NewtonEuler, vt.wrt, self, v)?;
        self.check_motion(Op::NewtonEuler, &at.motion, a)?;
        ensure(
            &checks::I1RefBody,
            Op::NewtonEuler,
            vt.wrt,
            at.motion.wrt,
            v,
            a,
        )?;
        ensure_kind(
            &checks::A3Kind,
            Op::NewtonEuler,
            AccelKindId::Spatial,
            at.kind,
            a,
        )?;
        Ok(self.newton_euler_kernel(v, a))
    }

    /// [`newton_euler`](Self::newton_euler) without the checks.
    #[inline]
    fn newton_euler_kernel(&self, v: &DynTwist<T>, a: &DynAcceleration<T>) -> DynWrench<T> {
        let inertial = self.coords.apply(a.as_coords());
        let gyroscopic = v.as_coords().cross_force(&self.coords.apply(v.as_coords()));
        DynWrench::assume_from_raw(
            WrenchTags {
                at: self.tags.about,
                on: self.tags.of,
                by: SourceId::NET,
                basis: self.tags.basis,
            },
            inertial.add(&gyroscopic),
        )
    }

    /// I1 (no inertial requirement): the kinetic energy `½ v·(I·v)`.
    #[inline]
    pub fn kinetic_energy(&self, v: &DynTwist<T>) -> Result<T, SemanticError> {
        self.check_motion(Op::KineticEnergy, &v.tags(), v)?;
        let half = T::one() / (T::one() + T::one());
        Ok(v.as_coords().dot(&self.coords.apply(v.as_coords())) * half)
    }
}

dyn_relation! {
    /// `Momentum(at|of, wrt, [basis])` with runtime tags; see
    /// [`Momentum`](crate::semantics::Momentum).
    DynMomentum, MotionTags, ForceCoords, Momentum, T1Negation
}
