#![cfg_attr(feature = "cli", doc = include_str!("../README.md"))]
#![deny(missing_docs)]
//!
//! # Module map
//!
//! - [`prelude`]: the types users touch most, for `use semdyn::prelude::*`.
//! - [`semantics`]: typed relations (tags in the types), the rule table, the witness
//!   traits that turn a violated rule into a compile error.
//! - [`checked`]: the runtime-checked twin for relations whose frames are known only at
//!   runtime, with the bridges `erase()` / `try_typed()`.
//! - [`model`]: the canonical robot model (one convention), fixed-joint merging with a
//!   map back to the source links, the model lint and its per-consumer table.
//! - [`formats`]: URDF, KDL chain, Featherstone, youBot-store table and DH adapters,
//!   each into the canonical model and back.
//! - [`dynamics`]: the typed engine (RNEA, gravity, Coriolis, CRBA, ABA), the
//!   fixed-size [`FixedChain<N>`](dynamics::FixedChain) for chains known at compile
//!   time, and the [`DynamicsEngine`](dynamics::DynamicsEngine) interface all engines
//!   share.
//! - [`conventions`]: independent KDL-style and Featherstone-style engines, for the
//!   cross-check.
//! - [`verify`]: the verifier, and [`Verified<Model>`](verify::Verified), the proof
//!   that only it makes and the controllers take.
//! - [`diagnose`]: naming the convention mistake (a catalogued kind on a link or
//!   joint, with fitted parameters) behind a difference from another model or table.
//! - [`bus`]: the arm's EtherCAT bus: semdyn's own I/O loop over ethercrab.
//! - [`report`]: reports semdyn writes: the conformance table against Pinocchio, KDL
//!   and MuJoCo ([`report::conformance`]).
//! - [`youbot`]: the KUKA youBot arm: joint-angle conventions as types, candle offsets,
//!   limits, the store model as the lint's reference, the arm typed link by link
//!   ([`youbot::chain`]).
//! - [`session`]: whole runs on the arm (gravity compensation): bring-up, the loop
//!   behind the safety layer, the report.
//! - [`sim`]: emulated hardware for tests and CI: the EtherCAT slave controller
//!   emulator and the youBot arm segment ([`sim::esc`]).
//! - [`testing`]: semdyn as the referee in your own tests: your engine against
//!   semdyn and the golden corpus, the mistake named when it differs.
//! - [`notation`]: the notation guide (`docs/NOTATION.md`), with compiled examples.
//! - [`guide`]: a tour (`docs/guide.md`), with compiled examples.

#[cfg(feature = "bus")]
pub mod bus;
pub mod checked;
#[cfg(feature = "control")]
pub mod control;
#[cfg(feature = "models")]
pub mod conventions;
#[cfg(feature = "models")]
pub mod diagnose;
#[cfg(feature = "models")]
pub mod dynamics;
#[cfg(feature = "models")]
pub mod formats;
#[cfg(feature = "identify")]
pub mod identify;
#[cfg(feature = "models")]
pub mod model;
#[cfg(feature = "models")]
pub mod report;
pub mod semantics;
#[cfg(all(feature = "control", feature = "sim"))]
pub mod session;
#[cfg(feature = "sim")]
pub mod sim;
#[cfg(feature = "testing")]
pub mod testing;
#[cfg(feature = "models")]
pub mod verify;
#[cfg(feature = "youbot")]
pub mod youbot;

#[doc = include_str!("../docs/NOTATION.md")]
pub mod notation {}

#[cfg(feature = "cli")]
#[doc = include_str!("../docs/guide.md")]
pub mod guide {}

// Last: where the compiler names a type in an error, it takes the first path it finds
// (`semdyn::semantics::Twist`), not the prelude's.
pub mod prelude;
