#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
//!
//! # Module map
//!
//! - [`semantics`]: typed relations (tags in the types), the rule table, the witness
//!   traits that turn a violated rule into a compile error.
//! - [`checked`]: the runtime-checked twin for relations whose frames are known only at
//!   runtime, with the bridges `erase()` / `try_typed()`.
//! - [`youbot`]: the KUKA youBot arm: joint-angle conventions as types, candle offsets, limits.
//! - [`notation`]: the notation guide (`docs/NOTATION.md`), with compiled examples.

pub mod checked;
pub mod formats;
pub mod model;
pub mod semantics;
pub mod youbot;

#[doc = include_str!("../docs/NOTATION.md")]
pub mod notation {}
