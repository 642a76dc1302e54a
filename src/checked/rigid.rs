//! [`DynRigid`]: the checked twin of [`Rigid`](crate::semantics::Rigid).

use super::error::{Op, SemanticError, ensure};
use crate::semantics::rules::checks;
use crate::semantics::{BodyId, Relation, RigidTags};

/// A runtime proof that body `a` is rigidly attached to body `b`.
///
/// Comes from a fixed joint of a loaded model, from [`DynRigid::same_body`], or from
/// the `unsafe` assertion [`DynRigid::assume`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DynRigid {
    pub(crate) tags: RigidTags,
}

impl DynRigid {
    /// Every body is rigidly attached to itself.
    pub const fn same_body(body: BodyId) -> DynRigid {
        DynRigid {
            tags: RigidTags { a: body, b: body },
        }
    }

    /// The two bodies.
    pub const fn tags(&self) -> RigidTags {
        self.tags
    }

    /// The same proof read the other way.
    pub const fn flip(&self) -> DynRigid {
        DynRigid {
            tags: RigidTags {
                a: self.tags.b,
                b: self.tags.a,
            },
        }
    }

    /// T6: chains `a` fixed to `b` and `b` fixed to `c` into `a` fixed to `c`.
    pub fn then(&self, next: &DynRigid) -> Result<DynRigid, SemanticError> {
        ensure(
            &checks::T6Chain,
            Op::ChainRigid,
            self.tags.b,
            next.tags.a,
            self,
            next,
        )?;
        Ok(DynRigid {
            tags: RigidTags {
                a: self.tags.a,
                b: next.tags.b,
            },
        })
    }
}

impl super::error::Describe for DynRigid {
    fn relation(&self) -> Relation {
        Relation::Rigid(self.tags)
    }
}
