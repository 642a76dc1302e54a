//! [`DynPosition`]: the checked twin of [`Position`](crate::semantics::Position).

use nalgebra::Vector3;

use super::error::{Op, SemanticError, ensure, ensure_chain};
use super::macros::dyn_relation;
use super::{DynOrientation, DynPose};
use crate::semantics::rules::checks;
use crate::semantics::{PositionTags, Real};

dyn_relation! {
    /// `Position(of, wrt, [basis])` with runtime tags; see
    /// [`Position`](crate::semantics::Position) for the semantics of each operation.
    DynPosition, PositionTags, Vector3, Position, P1Negation
}

impl<T: Real> DynPosition<T> {
    /// P1: the position of `wrt` relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynPosition<T> {
        let t = self.tags;
        DynPosition::assume_from_raw(
            PositionTags {
                of: t.wrt,
                wrt: t.of,
                basis: t.basis,
            },
            -self.coords,
        )
    }

    /// P2, P3, P4: `p_GF.compose(p_FE) = p_GE`.
    #[inline]
    pub fn compose(&self, rhs: &DynPosition<T>) -> Result<DynPosition<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure_chain(
            &checks::P2Chain,
            Op::Compose,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            rhs,
        )?;
        ensure(&checks::P3Basis, Op::Compose, l.basis, r.basis, self, rhs)?;
        Ok(self.compose_kernel(rhs))
    }

    /// [`compose`](Self::compose) without the checks.
    #[inline]
    fn compose_kernel(&self, rhs: &DynPosition<T>) -> DynPosition<T> {
        DynPosition::assume_from_raw(
            PositionTags {
                of: rhs.tags.of,
                wrt: self.tags.wrt,
                basis: self.tags.basis,
            },
            self.coords + rhs.coords,
        )
    }

    /// P5: moves the target point.
    #[inline]
    pub fn change_point(&self, q: &DynPosition<T>) -> Result<DynPosition<T>, SemanticError> {
        ensure(
            &checks::P5Point,
            Op::ChangePoint,
            self.tags.of,
            q.tags.wrt,
            self,
            q,
        )?;
        ensure(
            &checks::P5Basis,
            Op::ChangePoint,
            self.tags.basis,
            q.tags.basis,
            self,
            q,
        )?;
        Ok(self.change_point_kernel(q))
    }

    /// [`change_point`](Self::change_point) without the checks.
    #[inline]
    fn change_point_kernel(&self, q: &DynPosition<T>) -> DynPosition<T> {
        DynPosition::assume_from_raw(
            PositionTags {
                of: q.tags.of,
                ..self.tags
            },
            self.coords + q.coords,
        )
    }

    /// P6: moves the reference point.
    #[inline]
    pub fn change_ref_point(&self, q: &DynPosition<T>) -> Result<DynPosition<T>, SemanticError> {
        ensure(
            &checks::P6RefPoint,
            Op::ChangeRefPoint,
            self.tags.wrt,
            q.tags.of,
            self,
            q,
        )?;
        ensure(
            &checks::P6Basis,
            Op::ChangeRefPoint,
            self.tags.basis,
            q.tags.basis,
            self,
            q,
        )?;
        Ok(self.change_ref_point_kernel(q))
    }

    /// [`change_ref_point`](Self::change_ref_point) without the checks.
    #[inline]
    fn change_ref_point_kernel(&self, q: &DynPosition<T>) -> DynPosition<T> {
        DynPosition::assume_from_raw(
            PositionTags {
                wrt: q.tags.wrt,
                ..self.tags
            },
            q.coords + self.coords,
        )
    }

    /// P7: the same position in the rotation's reference basis.
    #[inline]
    pub fn express_in(&self, r: &DynOrientation<T>) -> Result<DynPosition<T>, SemanticError> {
        ensure(
            &checks::P7Basis,
            Op::ExpressIn,
            self.tags.basis,
            r.tags().of,
            self,
            r,
        )?;
        Ok(self.express_in_kernel(r))
    }

    /// [`express_in`](Self::express_in) without the checks.
    #[inline]
    fn express_in_kernel(&self, r: &DynOrientation<T>) -> DynPosition<T> {
        DynPosition::assume_from_raw(
            PositionTags {
                basis: r.tags().wrt,
                ..self.tags
            },
            r.as_coords() * self.coords,
        )
    }

    /// P6 + P7: re-references and re-expresses with a pose.
    #[inline]
    pub fn transform_by(&self, x: &DynPose<T>) -> Result<DynPosition<T>, SemanticError> {
        let src = x.tags().of;
        ensure(
            &checks::P6RefPoint,
            Op::TransformBy,
            self.tags.wrt,
            src.origin(),
            self,
            x,
        )?;
        ensure(
            &checks::P7Basis,
            Op::TransformBy,
            self.tags.basis,
            src.axes(),
            self,
            x,
        )?;
        Ok(self.transform_by_kernel(x))
    }

    /// [`transform_by`](Self::transform_by) without the checks.
    #[inline]
    fn transform_by_kernel(&self, x: &DynPose<T>) -> DynPosition<T> {
        let dst = x.tags().wrt;
        DynPosition::assume_from_raw(
            PositionTags {
                of: self.tags.of,
                wrt: dst.origin(),
                basis: dst.axes(),
            },
            x.as_coords().transform_point(&self.coords),
        )
    }

    /// The distance between the two points.
    #[inline]
    pub fn norm(&self) -> T {
        self.coords.norm()
    }
}
