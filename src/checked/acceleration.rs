//! [`DynAcceleration`]: the checked twin of [`Acceleration`](crate::semantics::Acceleration).

use super::error::{Op, SemanticError, ensure, ensure_chain, ensure_kind, ensure_operand};
use super::macros::{dyn_relation, dyn_superposition};
use super::{DynAngularVelocity, DynOrientation, DynPose, DynPosition, DynRigid, DynTwist};
use crate::semantics::rules::{checks, runtime_checks};
use crate::semantics::{
    AccelKindId, AccelerationTags, AngularTags, MotionCoords, MotionTags, Real, Relation,
};

dyn_relation! {
    /// `Acceleration(at|of, wrt, [basis], kind)` with runtime tags; see
    /// [`Acceleration`](crate::semantics::Acceleration).
    DynAcceleration, AccelerationTags, MotionCoords, Acceleration, T1Negation
}

dyn_superposition!(DynAcceleration {
    T7Point: motion.at,
    T7Body: motion.of,
    T7RefBody: motion.wrt,
    T7Basis: motion.basis,
}, kind kind);

impl<T: Real> DynAcceleration<T> {
    fn with_motion(&self, motion: MotionTags, coords: MotionCoords<T>) -> DynAcceleration<T> {
        DynAcceleration::assume_from_raw(
            AccelerationTags {
                motion,
                kind: self.tags.kind,
            },
            coords,
        )
    }

    fn require_kind(&self, op: Op, kind: AccelKindId) -> Result<(), SemanticError> {
        ensure_kind(&checks::A3Kind, op, kind, self.tags.kind, self)
    }

    fn require_own_twist(&self, op: Op, v: &DynTwist<T>) -> Result<(), SemanticError> {
        ensure_operand(
            &runtime_checks::A3Motion,
            op,
            Relation::Twist(self.tags.motion),
            v.relation(),
        )
    }

    /// T5: the same acceleration in the rotation's reference basis.
    #[inline]
    pub fn express_in(&self, r: &DynOrientation<T>) -> Result<DynAcceleration<T>, SemanticError> {
        let m = self.tags.motion;
        ensure(
            &checks::T5Basis,
            Op::ExpressIn,
            m.basis,
            r.tags().of,
            self,
            r,
        )?;
        Ok(self.with_motion(
            MotionTags {
                basis: r.tags().wrt,
                ..m
            },
            self.coords.rotate(r.as_coords()),
        ))
    }

    /// T6: relabels the reference body as a body rigidly attached to it.
    #[inline]
    pub fn rebase_rigid(&self, r: &DynRigid) -> Result<DynAcceleration<T>, SemanticError> {
        let m = self.tags.motion;
        ensure(&checks::T6Wrt, Op::RebaseRigid, m.wrt, r.tags().a, self, r)?;
        Ok(self.with_motion(
            MotionTags {
                wrt: r.tags().b,
                ..m
            },
            self.coords,
        ))
    }

    /// T6: relabels the body as a body rigidly attached to it.
    #[inline]
    pub fn rebody_rigid(&self, r: &DynRigid) -> Result<DynAcceleration<T>, SemanticError> {
        let m = self.tags.motion;
        ensure(&checks::T6Of, Op::RebodyRigid, m.of, r.tags().a, self, r)?;
        Ok(self.with_motion(
            MotionTags {
                of: r.tags().b,
                ..m
            },
            self.coords,
        ))
    }

    /// T4 (spatial only, A3): the same spatial acceleration at another point.
    #[inline]
    pub fn change_point(&self, q: &DynPosition<T>) -> Result<DynAcceleration<T>, SemanticError> {
        let m = self.tags.motion;
        self.require_kind(Op::ChangePoint, AccelKindId::Spatial)?;
        ensure(
            &checks::T4Point,
            Op::ChangePoint,
            m.at,
            q.tags().wrt,
            self,
            q,
        )?;
        ensure(
            &checks::T4Basis,
            Op::ChangePoint,
            m.basis,
            q.tags().basis,
            self,
            q,
        )?;
        Ok(self.change_point_kernel(q))
    }

    /// [`change_point`](Self::change_point) without the checks (spatial only).
    #[inline]
    fn change_point_kernel(&self, q: &DynPosition<T>) -> DynAcceleration<T> {
        self.with_motion(
            MotionTags {
                at: q.tags().of,
                ..self.tags.motion
            },
            self.coords.shift(q.as_coords()),
        )
    }

    /// T5 (spatial only, A3): the Plücker motion transform.
    #[inline]
    pub fn transform_by(&self, x: &DynPose<T>) -> Result<DynAcceleration<T>, SemanticError> {
        let (m, src) = (self.tags.motion, x.tags().of);
        self.require_kind(Op::TransformBy, AccelKindId::Spatial)?;
        ensure(
            &checks::T5Point,
            Op::TransformBy,
            m.at,
            src.origin(),
            self,
            x,
        )?;
        ensure(
            &checks::T5Basis,
            Op::TransformBy,
            m.basis,
            src.axes(),
            self,
            x,
        )?;
        Ok(self.transform_by_kernel(x))
    }

    /// [`transform_by`](Self::transform_by) without the checks (spatial only).
    #[inline]
    fn transform_by_kernel(&self, x: &DynPose<T>) -> DynAcceleration<T> {
        let dst = x.tags().wrt;
        self.with_motion(
            MotionTags {
                at: dst.origin(),
                basis: dst.axes(),
                ..self.tags.motion
            },
            self.coords.transform(x.as_coords()),
        )
    }

    /// A1: `a_EC = a_ED + a_DC + v_ED ×ₘ v_DC`.
    pub fn compose_moving(
        &self,
        v_ed: &DynTwist<T>,
        a_dc: &DynAcceleration<T>,
        v_dc: &DynTwist<T>,
    ) -> Result<DynAcceleration<T>, SemanticError> {
        let (l, r) = (self.tags.motion, a_dc.tags.motion);
        self.require_kind(Op::ComposeMoving, AccelKindId::Spatial)?;
        a_dc.require_kind(Op::ComposeMoving, AccelKindId::Spatial)?;
        ensure(&checks::A1Point, Op::ComposeMoving, l.at, r.at, self, a_dc)?;
        ensure_chain(
            &checks::A1Chain,
            Op::ComposeMoving,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            a_dc,
        )?;
        ensure(
            &checks::A1Basis,
            Op::ComposeMoving,
            l.basis,
            r.basis,
            self,
            a_dc,
        )?;
        ensure_operand(
            &runtime_checks::A1Motion,
            Op::ComposeMoving,
            Relation::Twist(l),
            v_ed.relation(),
        )?;
        ensure_operand(
            &runtime_checks::A1Motion,
            Op::ComposeMoving,
            Relation::Twist(MotionTags {
                at: l.at,
                basis: l.basis,
                ..r
            }),
            v_dc.relation(),
        )?;
        Ok(self.compose_moving_kernel(v_ed, a_dc, v_dc))
    }

    /// [`compose_moving`](Self::compose_moving) without the checks.
    #[inline]
    fn compose_moving_kernel(
        &self,
        v_ed: &DynTwist<T>,
        a_dc: &DynAcceleration<T>,
        v_dc: &DynTwist<T>,
    ) -> DynAcceleration<T> {
        let coupling = v_ed.as_coords().cross_motion(v_dc.as_coords());
        DynAcceleration::assume_from_raw(
            AccelerationTags {
                motion: MotionTags {
                    of: a_dc.tags.motion.of,
                    ..self.tags.motion
                },
                kind: AccelKindId::Spatial,
            },
            self.coords.add(&a_dc.coords).add(&coupling),
        )
    }

    /// A3: the classical acceleration of the same motion, given its twist.
    pub fn to_classical(&self, v: &DynTwist<T>) -> Result<DynAcceleration<T>, SemanticError> {
        self.require_kind(Op::ToClassical, AccelKindId::Spatial)?;
        self.require_own_twist(Op::ToClassical, v)?;
        Ok(DynAcceleration::assume_from_raw(
            AccelerationTags {
                kind: AccelKindId::Classical,
                ..self.tags
            },
            self.coords.spatial_to_classical(v.as_coords()),
        ))
    }

    /// A3: the spatial acceleration of the same motion, given its twist.
    pub fn to_spatial(&self, v: &DynTwist<T>) -> Result<DynAcceleration<T>, SemanticError> {
        self.require_kind(Op::ToSpatial, AccelKindId::Classical)?;
        self.require_own_twist(Op::ToSpatial, v)?;
        Ok(DynAcceleration::assume_from_raw(
            AccelerationTags {
                kind: AccelKindId::Spatial,
                ..self.tags
            },
            self.coords.classical_to_spatial(v.as_coords()),
        ))
    }

    /// T4 + A3: moves the point of a classical acceleration, given the angular velocity.
    pub fn change_point_with(
        &self,
        q: &DynPosition<T>,
        w: &DynAngularVelocity<T>,
    ) -> Result<DynAcceleration<T>, SemanticError> {
        let m = self.tags.motion;
        self.require_kind(Op::ChangePointWith, AccelKindId::Classical)?;
        ensure(
            &checks::T4Point,
            Op::ChangePointWith,
            m.at,
            q.tags().wrt,
            self,
            q,
        )?;
        ensure(
            &checks::T4Basis,
            Op::ChangePointWith,
            m.basis,
            q.tags().basis,
            self,
            q,
        )?;
        ensure_operand(
            &runtime_checks::A3Motion,
            Op::ChangePointWith,
            Relation::AngularVelocity(AngularTags {
                of: m.of,
                wrt: m.wrt,
                basis: m.basis,
            }),
            w.relation(),
        )?;
        Ok(self.with_motion(
            MotionTags {
                at: q.tags().of,
                ..m
            },
            self.coords.shift_classical(q.as_coords(), w.as_coords()),
        ))
    }
}
