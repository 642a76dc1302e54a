//! The checked twin of [`Term`]: terms of checked accelerations and wrenches, which add
//! only to terms.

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

        impl<T: Real> Term<$name<T>> {
            /// Superposes a term with identical tags (the checked `term + term`); a term
            /// never adds to a relation.
            #[inline]
            pub fn try_add(&self, term: &Term<$name<T>>) -> Result<Self, SemanticError> {
                self.relation.try_add(&term.relation).map(Term::new)
            }
        }
    };
}

dyn_term!(DynAcceleration, MotionCoords);
dyn_term!(DynWrench, ForceCoords);
