//! One adapter per source convention, each converting into the canonical
//! [`Model`](crate::model::Model) and back.
//!
//! | module | convention | file |
//! |---|---|---|
//! | [`urdf`] | URDF: joint frame = child link frame, rpy = Rz·Ry·Rx, inertia about the CoM in the inertial frame | `.urdf` |
//! | [`kdl`] | KDL chain: segment frame = tip frame, joint axis in the segment root frame, inertia in the tip frame | `.kdl.toml` |
//! | [`featherstone`] | Featherstone: parent array, `Xtree` Plücker transforms, spatial inertia in body coordinates | `.featherstone.toml` |
//! | [`youbot_store`] | youBot-store table: CoM in the joint frame, principal moments, Z-Y-X angles as Rx·Ry·Rz | `.store.toml` |
//! | [`dh`] | DH tables, standard or modified (Craig), the variant required | `.dh.toml` |
//!
//! Every conversion goes through the typed relations with the role markers of
//! [`model::roles`](crate::model::roles): a conversion whose frames do not chain does
//! not compile. [`read`] picks the adapter from the file.

pub mod common;
pub mod dh;
pub mod featherstone;
pub mod kdl;
pub mod urdf;
pub mod youbot_store;

pub use common::{Format, FormatError, read, read_str, write};
