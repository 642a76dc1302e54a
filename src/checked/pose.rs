//! [`DynPose`]: the checked twin of [`Pose`](crate::semantics::Pose).

use super::error::{Op, SemanticError, ensure, ensure_chain};
use super::macros::dyn_relation;
use super::{DynOrientation, DynPosition};
use crate::semantics::rules::checks;
use crate::semantics::{FrameId, OrientationTags, PoseCoords, PoseTags, PositionTags, Real};

dyn_relation! {
    /// `Pose({of}, {wrt})` with runtime tags; see [`Pose`](crate::semantics::Pose).
    DynPose, PoseTags, PoseCoords, Pose, X2Negation
}

impl<T: Real> DynPose<T> {
    /// The pose of a frame relative to itself.
    pub fn identity(frame: FrameId) -> DynPose<T> {
        DynPose::assume_from_raw(
            PoseTags {
                of: frame,
                wrt: frame,
            },
            PoseCoords::identity(),
        )
    }

    /// X1: assembles the pose of `of` relative to `wrt` from the orientation of `of`'s
    /// axes relative to `wrt`'s axes and the position of `of`'s origin relative to
    /// `wrt`'s origin in `wrt`'s axes.
    pub fn from_parts(
        of: FrameId,
        wrt: FrameId,
        orientation: &DynOrientation<T>,
        position: &DynPosition<T>,
    ) -> Result<DynPose<T>, SemanticError> {
        let pose = DynPose::assume_from_raw(
            PoseTags { of, wrt },
            PoseCoords {
                rotation: *orientation.as_coords(),
                translation: *position.as_coords(),
            },
        );
        let (r, p) = (orientation.tags(), position.tags());
        ensure(
            &checks::X1Axes,
            Op::FromParts,
            of.axes(),
            r.of,
            &pose,
            orientation,
        )?;
        ensure(
            &checks::X1RefAxes,
            Op::FromParts,
            wrt.axes(),
            r.wrt,
            &pose,
            orientation,
        )?;
        ensure(
            &checks::X1Origin,
            Op::FromParts,
            of.origin(),
            p.of,
            &pose,
            position,
        )?;
        ensure(
            &checks::X1RefOrigin,
            Op::FromParts,
            wrt.origin(),
            p.wrt,
            &pose,
            position,
        )?;
        ensure(
            &checks::X1Basis,
            Op::FromParts,
            wrt.axes(),
            p.basis,
            &pose,
            position,
        )?;
        Ok(pose)
    }

    /// The orientation part.
    #[inline]
    pub fn orientation(&self) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: self.tags.of.axes(),
                wrt: self.tags.wrt.axes(),
            },
            self.coords.rotation,
        )
    }

    /// The position part.
    #[inline]
    pub fn position(&self) -> DynPosition<T> {
        DynPosition::assume_from_raw(
            PositionTags {
                of: self.tags.of.origin(),
                wrt: self.tags.wrt.origin(),
                basis: self.tags.wrt.axes(),
            },
            self.coords.translation,
        )
    }

    /// X2: the pose of `wrt` relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynPose<T> {
        DynPose::assume_from_raw(
            PoseTags {
                of: self.tags.wrt,
                wrt: self.tags.of,
            },
            self.coords.inverse(),
        )
    }

    /// X2: `X_AB.compose(X_BC) = X_AC`.
    #[inline]
    pub fn compose(&self, rhs: &DynPose<T>) -> Result<DynPose<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure_chain(
            &checks::X2Chain,
            Op::Compose,
            (l.of, l.wrt),
            (r.of, r.wrt),
            self,
            rhs,
        )?;
        Ok(self.compose_kernel(rhs))
    }

    /// [`compose`](Self::compose) without the checks.
    #[inline]
    fn compose_kernel(&self, rhs: &DynPose<T>) -> DynPose<T> {
        DynPose::assume_from_raw(
            PoseTags {
                of: rhs.tags.of,
                wrt: self.tags.wrt,
            },
            self.coords.compose(&rhs.coords),
        )
    }
}
