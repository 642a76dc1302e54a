//! The runtime forms of the two `unsafe` assertions (see
//! [`semantics::assertions`](crate::semantics::assertions)): a body is inertial, two
//! bodies are rigidly attached. The checked layer's only module that allows `unsafe`;
//! nothing in it touches memory.
#![allow(unsafe_code)]

use core::any::TypeId;

use super::error::SemanticError;
use super::names::{Names, NamesError};
use super::rigid::DynRigid;
use crate::semantics::{Body, BodyId, Relation, Rigid, RigidTags, TagKind};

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

    /// G3: the typed proof, if the bodies are `A` and `B`.
    ///
    /// A proof of one body to itself (`a == b`) only types as `Rigid<A, A>`: two marker
    /// types that share a runtime name are not thereby rigidly attached.
    pub fn try_typed<A: Body, B: Body>(&self) -> Result<Rigid<A, B>, SemanticError> {
        let expected = RigidTags {
            a: A::TAG,
            b: B::TAG,
        };
        let aliased = self.tags.a == self.tags.b && TypeId::of::<A>() != TypeId::of::<B>();
        if self.tags == expected && !aliased {
            // SAFETY: a DynRigid is itself a proof (from a fixed joint, `same_body`, a
            // checked chain, or an `unsafe` assertion) about the bodies its tags name;
            // only the labels are re-typed, after checking them, and a proof of one body
            // to itself never relabels one marker type as another.
            Ok(unsafe { Rigid::assume() })
        } else {
            Err(SemanticError::Boundary {
                rule: crate::semantics::RuleId::G3,
                expected: Relation::Rigid(expected),
                found: Relation::Rigid(self.tags),
            })
        }
    }
}
