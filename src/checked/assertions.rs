//! The runtime forms of the two `unsafe` assertions (see
//! [`semantics::assertions`](crate::semantics::assertions)): a body is inertial, two
//! bodies are rigidly attached. The checked layer's only module that allows `unsafe`;
//! nothing in it touches memory.
#![allow(unsafe_code)]

use super::names::{Names, NamesError};
use super::rigid::DynRigid;
use crate::semantics::{Body, BodyId, Rigid, RigidTags, TagKind};

impl Names {
    /// Interns a body asserted to be an inertial reference.
    ///
    /// # Safety
    ///
    /// As [`Inertial`](crate::semantics::Inertial): the caller asserts that the body does
    /// not accelerate or rotate. Not a memory-safety contract.
    pub unsafe fn assume_inertial_body(&mut self, name: &str) -> Result<BodyId, NamesError> {
        self.intern(TagKind::Body, name, true)
            .map(BodyId::from_info)
    }
}

impl DynRigid {
    /// Asserts that body `a` is rigidly attached to body `b`.
    ///
    /// # Safety
    ///
    /// As [`Rigid::assume`]: the caller asserts that there is no relative motion.
    /// Not a memory-safety contract.
    pub const unsafe fn assume(a: BodyId, b: BodyId) -> DynRigid {
        DynRigid {
            tags: RigidTags { a, b },
        }
    }

    /// The typed proof about the bodies this proof names, once
    /// [`try_typed`](DynRigid::try_typed) has checked the labels.
    pub(crate) fn retyped<A: Body, B: Body>(&self) -> Rigid<A, B> {
        // SAFETY: a DynRigid is itself a proof (from a fixed joint, `same_body`, a
        // checked chain, or an `unsafe` assertion) about the bodies its tags name; only
        // the labels are re-typed, after `try_typed` has checked them, and a proof of one
        // body to itself never relabels one marker type as another.
        unsafe { Rigid::assume() }
    }
}
