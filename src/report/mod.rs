//! Reports semdyn writes: the conformance table against the real libraries.

pub mod conformance;
