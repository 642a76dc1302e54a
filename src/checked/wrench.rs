//! [`DynWrench`], [`DynMoment`], [`DynForce`]: the checked twins of the wrench and its parts.

use nalgebra::Vector3;

use super::error::{Op, SemanticError, ensure};
use super::macros::{dyn_relation, dyn_superposition};
use super::{DynOrientation, DynPose, DynPosition};
use crate::semantics::rules::checks;
use crate::semantics::{ForceCoords, ForceTags, Real, SourceId, WrenchTags};

dyn_relation! {
    /// `Wrench(at|on by by, [basis])` with runtime tags; see
    /// [`Wrench`](crate::semantics::Wrench).
    DynWrench, WrenchTags, ForceCoords, Wrench
}

dyn_superposition!(DynWrench {
    F1Point: at,
    F1Body: on,
    F1Source: by,
    F1Basis: basis
});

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

    /// F2: the same wrench about another point.
    #[inline]
    pub fn change_point(&self, q: &DynPosition<T>) -> Result<DynWrench<T>, SemanticError> {
        ensure(
            &checks::F2Point,
            Op::ChangePoint,
            self.tags.at,
            q.tags().wrt,
            self,
            q,
        )?;
        ensure(
            &checks::F2Basis,
            Op::ChangePoint,
            self.tags.basis,
            q.tags().basis,
            self,
            q,
        )?;
        Ok(self.change_point_unchecked(q))
    }

    /// [`change_point`](Self::change_point) without the checks.
    #[inline]
    pub fn change_point_unchecked(&self, q: &DynPosition<T>) -> DynWrench<T> {
        DynWrench::assume_from_raw(
            WrenchTags {
                at: q.tags().of,
                ..self.tags
            },
            self.coords.shift(q.as_coords()),
        )
    }

    /// F3: the same wrench in the rotation's reference basis.
    #[inline]
    pub fn express_in(&self, r: &DynOrientation<T>) -> Result<DynWrench<T>, SemanticError> {
        ensure(
            &checks::F3Basis,
            Op::ExpressIn,
            self.tags.basis,
            r.tags().of,
            self,
            r,
        )?;
        Ok(self.express_in_unchecked(r))
    }

    /// [`express_in`](Self::express_in) without the checks.
    #[inline]
    pub fn express_in_unchecked(&self, r: &DynOrientation<T>) -> DynWrench<T> {
        DynWrench::assume_from_raw(
            WrenchTags {
                basis: r.tags().wrt,
                ..self.tags
            },
            self.coords.rotate(r.as_coords()),
        )
    }

    /// F3: the dual (force) Plücker transform.
    #[inline]
    pub fn transform_by(&self, x: &DynPose<T>) -> Result<DynWrench<T>, SemanticError> {
        let src = x.tags().of;
        ensure(
            &checks::F3Point,
            Op::TransformBy,
            self.tags.at,
            src.origin(),
            self,
            x,
        )?;
        ensure(
            &checks::F3Basis,
            Op::TransformBy,
            self.tags.basis,
            src.axes(),
            self,
            x,
        )?;
        Ok(self.transform_by_unchecked(x))
    }

    /// [`transform_by`](Self::transform_by) without the checks.
    #[inline]
    pub fn transform_by_unchecked(&self, x: &DynPose<T>) -> DynWrench<T> {
        let dst = x.tags().wrt;
        DynWrench::assume_from_raw(
            WrenchTags {
                at: dst.origin(),
                basis: dst.axes(),
                ..self.tags
            },
            self.coords.transform(x.as_coords()),
        )
    }

    /// F5: the equal and opposite wrench; only a wrench exerted by a body has one.
    #[inline]
    pub fn reaction(&self) -> Result<DynWrench<T>, SemanticError> {
        let t = self.tags;
        match t.by.as_body() {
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

    /// F1: this wrench as a contribution to the resultant.
    #[inline]
    pub fn into_net(&self) -> DynWrench<T> {
        DynWrench::assume_from_raw(
            WrenchTags {
                by: SourceId::NET,
                ..self.tags
            },
            self.coords,
        )
    }
}

dyn_relation! {
    /// `Moment(at|on by by, [basis])` with runtime tags; see
    /// [`Moment`](crate::semantics::Moment).
    DynMoment, WrenchTags, Vector3, Moment
}

dyn_superposition!(DynMoment {
    F1Point: at,
    F1Body: on,
    F1Source: by,
    F1Basis: basis
});

impl<T: Real> DynMoment<T> {
    /// F3: the same moment in the rotation's reference basis.
    #[inline]
    pub fn express_in(&self, r: &DynOrientation<T>) -> Result<DynMoment<T>, SemanticError> {
        ensure(
            &checks::F3Basis,
            Op::ExpressIn,
            self.tags.basis,
            r.tags().of,
            self,
            r,
        )?;
        Ok(DynMoment::assume_from_raw(
            WrenchTags {
                basis: r.tags().wrt,
                ..self.tags
            },
            r.as_coords() * self.coords,
        ))
    }
}

dyn_relation! {
    /// `Force(on by by, [basis])` with runtime tags; see [`Force`](crate::semantics::Force).
    DynForce, ForceTags, Vector3, Force
}

dyn_superposition!(DynForce {
    F1Body: on,
    F1Source: by,
    F1Basis: basis
});

impl<T: Real> DynForce<T> {
    /// F3: the same force in the rotation's reference basis.
    #[inline]
    pub fn express_in(&self, r: &DynOrientation<T>) -> Result<DynForce<T>, SemanticError> {
        ensure(
            &checks::F3Basis,
            Op::ExpressIn,
            self.tags.basis,
            r.tags().of,
            self,
            r,
        )?;
        Ok(DynForce::assume_from_raw(
            ForceTags {
                basis: r.tags().wrt,
                ..self.tags
            },
            r.as_coords() * self.coords,
        ))
    }
}
