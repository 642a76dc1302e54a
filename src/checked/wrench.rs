//! [`DynWrench`], [`DynMoment`], [`DynForce`]: the checked twins of the wrench and its parts.

use nalgebra::Vector3;

use super::error::{Op, SemanticError, ensure};
use super::macros::{
    dyn_point_and_basis_changes, dyn_relation, dyn_superposition, dyn_vector_express_in,
};
use crate::semantics::rules::{checks, runtime_checks};
use crate::semantics::{ForceCoords, ForceTags, Real, SourceId, WrenchTags};

dyn_relation! {
    /// `Wrench(at|on by by, [basis])` with runtime tags; see
    /// [`Wrench`](crate::semantics::Wrench).
    DynWrench, WrenchTags, ForceCoords, Wrench, F5Negation
}

dyn_point_and_basis_changes!(
    DynWrench, WrenchTags { point: at, basis: basis },
    change_point: "F2: the same wrench about another point." [F2Point, F2Basis],
    express_in: "F3: the same wrench in the rotation's reference basis." [F3Basis],
    transform_by: "F3: the dual (force) Plücker transform." [F3Point, F3Basis],
);

dyn_superposition!(DynWrench {
    F1Point: at,
    F1Body: on,
    F1Source: by,
    F1Basis: basis
}, contribution by);

impl<T: Real> DynWrench<T> {
    /// F1: assembles a wrench from its moment and force.
    pub fn from_parts(
        moment: &DynMoment<T>,
        force: &DynForce<T>,
    ) -> Result<DynWrench<T>, SemanticError> {
        let (m, f) = (moment.tags, force.tags);
        ensure(&checks::F1Body, Op::FromParts, m.on, f.on, moment, force)?;
        ensure(&checks::F1Source, Op::FromParts, m.by, f.by, moment, force)?;
        ensure(
            &checks::F1Basis,
            Op::FromParts,
            m.basis,
            f.basis,
            moment,
            force,
        )?;
        Ok(DynWrench::assume_from_raw(
            m,
            ForceCoords {
                moment: moment.coords,
                force: force.coords,
            },
        ))
    }

    /// The moment part.
    #[inline]
    pub fn moment(&self) -> DynMoment<T> {
        DynMoment::assume_from_raw(self.tags, self.coords.moment)
    }

    /// The force part.
    #[inline]
    pub fn force(&self) -> DynForce<T> {
        let t = self.tags;
        DynForce::assume_from_raw(
            ForceTags {
                on: t.on,
                by: t.by,
                basis: t.basis,
            },
            self.coords.force,
        )
    }

    /// F5: the equal and opposite wrench; only a wrench exerted by a body has one.
    #[inline]
    pub fn reaction(&self) -> Result<DynWrench<T>, SemanticError> {
        let t = self.tags;
        match t.by.as_body() {
            Some(by) if by == t.on => Err(SemanticError::NoReaction {
                rule: runtime_checks::F5Distinct.rule,
                check: &runtime_checks::F5Distinct,
                wrench: self.relation(),
            }),
            Some(by) => Ok(DynWrench::assume_from_raw(
                WrenchTags {
                    on: by,
                    by: SourceId::body(t.on),
                    ..t
                },
                self.coords.neg(),
            )),
            None => Err(SemanticError::NoReaction {
                rule: checks::F5Body.rule,
                check: &checks::F5Body,
                wrench: self.relation(),
            }),
        }
    }

    /// Removed (F1): made one contribution pass for the resultant; see
    /// [`into_partial`](Self::into_partial).
    #[doc(hidden)]
    pub fn into_net<A>(&self, a: &A) -> DynWrench<T>
    where
        A: crate::semantics::refusal::G2Removed<crate::semantics::refusal::removed::IntoNet>,
    {
        crate::semantics::refusal::G2Removed::refused(a)
    }

    /// F1: this wrench as a contribution to a partial sum (the source becomes
    /// `partial`); a resultant (by `net`) is no contribution.
    #[inline]
    pub fn into_partial(&self) -> Result<DynWrench<T>, SemanticError> {
        super::error::ensure_contribution(
            &checks::F1Contribution,
            Op::IntoPartial,
            self.tags.by,
            self,
            self,
        )?;
        Ok(DynWrench::assume_from_raw(
            WrenchTags {
                by: SourceId::PARTIAL,
                ..self.tags
            },
            self.coords,
        ))
    }
}

dyn_relation! {
    /// `Moment(at|on by by, [basis])` with runtime tags; see
    /// [`Moment`](crate::semantics::Moment).
    DynMoment, WrenchTags, Vector3, Moment, F5Negation
}

dyn_vector_express_in!(
    DynMoment,
    WrenchTags,
    F3Basis,
    "F3: the same moment in the rotation's reference basis."
);

dyn_superposition!(DynMoment {
    F1Point: at,
    F1Body: on,
    F1Source: by,
    F1Basis: basis
}, contribution by);

dyn_relation! {
    /// `Force(on by by, [basis])` with runtime tags; see [`Force`](crate::semantics::Force).
    DynForce, ForceTags, Vector3, Force, F5Negation
}

dyn_vector_express_in!(
    DynForce,
    ForceTags,
    F3Basis,
    "F3: the same force in the rotation's reference basis."
);

dyn_superposition!(DynForce {
    F1Body: on,
    F1Source: by,
    F1Basis: basis
}, contribution by);
