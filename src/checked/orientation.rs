//! [`DynOrientation`]: the checked twin of [`Orientation`](crate::semantics::Orientation).

use nalgebra::Rotation3;

use super::error::{Op, SemanticError, ensure, ensure_chain};
use super::macros::dyn_relation;
use crate::semantics::rules::checks;
use crate::semantics::{OrientationTags, Real};

dyn_relation! {
    /// `Orientation([of], [wrt])` with runtime tags; see
    /// [`Orientation`](crate::semantics::Orientation).
    DynOrientation, OrientationTags, Rotation3, Orientation, O1Negation
}

impl<T: Real> DynOrientation<T> {
    /// The orientation of a frame relative to itself.
    pub fn identity(basis: crate::semantics::BasisId) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: basis,
                wrt: basis,
            },
            Rotation3::identity(),
        )
    }

    /// O1: the orientation of `wrt` relative to `of`.
    #[inline]
    pub fn inverse(&self) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: self.tags.wrt,
                wrt: self.tags.of,
            },
            self.coords.inverse(),
        )
    }

    /// O2: `R_AB.compose(R_BC) = R_AC`.
    #[inline]
    pub fn compose(&self, rhs: &DynOrientation<T>) -> Result<DynOrientation<T>, SemanticError> {
        let (l, r) = (self.tags, rhs.tags);
        ensure_chain(
            &checks::O2Chain,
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
    fn compose_kernel(&self, rhs: &DynOrientation<T>) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: rhs.tags.of,
                wrt: self.tags.wrt,
            },
            self.coords * rhs.coords,
        )
    }

    /// O4: replaces the frame, given the orientation of the new frame relative to it.
    #[inline]
    pub fn change_orientation_frame(
        &self,
        q: &DynOrientation<T>,
    ) -> Result<DynOrientation<T>, SemanticError> {
        ensure(
            &checks::O4Frame,
            Op::ChangeOrientationFrame,
            self.tags.of,
            q.tags.wrt,
            self,
            q,
        )?;
        Ok(self.change_orientation_frame_kernel(q))
    }

    /// [`change_orientation_frame`](Self::change_orientation_frame) without the checks.
    #[inline]
    fn change_orientation_frame_kernel(&self, q: &DynOrientation<T>) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: q.tags.of,
                wrt: self.tags.wrt,
            },
            self.coords * q.coords,
        )
    }

    /// O4: replaces the reference frame, given its orientation relative to the new one.
    #[inline]
    pub fn change_ref_orientation_frame(
        &self,
        q: &DynOrientation<T>,
    ) -> Result<DynOrientation<T>, SemanticError> {
        ensure(
            &checks::O4RefFrame,
            Op::ChangeRefOrientationFrame,
            self.tags.wrt,
            q.tags.of,
            self,
            q,
        )?;
        Ok(self.change_ref_orientation_frame_kernel(q))
    }

    /// [`change_ref_orientation_frame`](Self::change_ref_orientation_frame) without the checks.
    #[inline]
    fn change_ref_orientation_frame_kernel(&self, q: &DynOrientation<T>) -> DynOrientation<T> {
        DynOrientation::assume_from_raw(
            OrientationTags {
                of: self.tags.of,
                wrt: q.tags.wrt,
            },
            q.coords * self.coords,
        )
    }

    /// The rotation angle in `[0, π]`.
    #[inline]
    pub fn angle(&self) -> T {
        self.coords.angle()
    }
}
