//! Reports semdyn writes: the conformance table against the real libraries, and the
//! diagnosis of a convention mismatch; the line charts both draw with.

pub mod conformance;
pub mod diagnosis;
pub mod plot;
