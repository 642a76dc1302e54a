//! The checked twin of [`Term`]: terms of checked accelerations and wrenches.

use super::error::SemanticError;
use super::{DynAcceleration, DynWrench};
use crate::semantics::{ForceCoords, MotionCoords, Real, Relation, Term};

macro_rules! dyn_term {
    ($name:ident, $coords:ident) => {
        impl<T: Real> Term<$name<T>> {
            /// The raw coordinates of the term.
            #[inline]
            pub const fn as_coords(&self) -> &$coords<T> {
                self.relation.as_coords()
            }

            /// The tags of the relation this is a term of.
            #[inline]
            pub const fn relation(&self) -> Relation {
                self.relation.relation()
            }
        }

        impl<T: Real> $name<T> {
            /// Superposes a term with identical tags (the checked `relation + term`).
            #[inline]
            pub fn try_add_term(&self, term: &Term<$name<T>>) -> Result<Self, SemanticError> {
                self.try_add(&term.relation)
            }

            /// Removes a term with identical tags (the checked `relation - term`).
            #[inline]
            pub fn try_sub_term(&self, term: &Term<$name<T>>) -> Result<Self, SemanticError> {
                self.try_sub(&term.relation)
            }
        }
    };
}

dyn_term!(DynAcceleration, MotionCoords);
dyn_term!(DynWrench, ForceCoords);
