//! Engines that compute the way the reference libraries do, each in its own
//! conventions, fed through [`formats`](crate::formats); they share no arithmetic
//! with [`dynamics`](crate::dynamics), which is what makes the cross-check worth
//! something.

pub mod featherstone;
pub mod kdl;
