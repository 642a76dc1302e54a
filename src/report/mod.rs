//! Reports semdyn writes: the conformance table against the real libraries, and the
//! diagnosis of a convention mismatch.

pub mod conformance;
pub mod diagnosis;
