//! One adapter per source convention, each converting into the canonical
//! [`Model`] and back.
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
pub mod table;
pub mod urdf;
pub mod youbot_store;

pub use common::FormatError;

use std::path::Path;

use crate::model::Model;

/// The model file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// URDF (XML).
    Urdf,
    /// KDL chain (TOML).
    Kdl,
    /// Featherstone model (TOML).
    Featherstone,
    /// youBot-store parameter table (TOML).
    YoubotStore,
    /// DH table (TOML).
    Dh,
}

impl Format {
    /// All formats.
    pub const ALL: [Format; 5] = [
        Format::Urdf,
        Format::Kdl,
        Format::Featherstone,
        Format::YoubotStore,
        Format::Dh,
    ];

    /// The name used on the command line and in TOML `format = "..."` keys.
    pub const fn name(self) -> &'static str {
        match self {
            Format::Urdf => "urdf",
            Format::Kdl => "kdl",
            Format::Featherstone => "featherstone",
            Format::YoubotStore => "youbot-store",
            Format::Dh => "dh",
        }
    }

    /// The format named `name`.
    pub fn from_name(name: &str) -> Option<Format> {
        Format::ALL.into_iter().find(|f| f.name() == name)
    }

    /// Tells the format from the contents: XML is URDF; a TOML file names its
    /// format in a top-level `format = "..."` key.
    pub fn detect(text: &str) -> Option<Format> {
        let t = text.trim_start_matches('\u{feff}').trim_start();
        if t.starts_with('<') {
            return Some(Format::Urdf);
        }
        let value: toml::Table = toml::from_str(text).ok()?;
        value.get("format")?.as_str().and_then(Format::from_name)
    }
}

/// Reads the model in `path`, in `format` or the detected one.
pub fn read(path: &Path, format: Option<Format>) -> Result<Model, FormatError> {
    let text = std::fs::read_to_string(path).map_err(|source| FormatError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let format = match format.or_else(|| Format::detect(&text)) {
        Some(f) => f,
        None => {
            // Not XML: if it is not even TOML, the parser's message (with the line)
            // says more than "unknown format".
            let t = text.trim_start_matches('\u{feff}').trim_start();
            if !t.is_empty()
                && !t.starts_with('<')
                && let Err(e) = toml::from_str::<toml::Table>(&text)
            {
                return Err(FormatError::Toml {
                    format: "toml",
                    message: format!("{e}(not XML, and not valid TOML)"),
                });
            }
            return Err(FormatError::UnknownFormat(path.display().to_string()));
        }
    };
    read_str(&text, format)
}

/// Reads a model from text in `format`.
pub fn read_str(text: &str, format: Format) -> Result<Model, FormatError> {
    match format {
        Format::Urdf => urdf::read(text),
        Format::Kdl => kdl::read(text),
        Format::Featherstone => featherstone::read(text),
        Format::YoubotStore => youbot_store::read(text),
        Format::Dh => dh::read(text),
    }
}

/// Writes `model` in `format`.
pub fn write(model: &Model, format: Format) -> Result<String, FormatError> {
    match format {
        Format::Urdf => Ok(urdf::write(model)),
        Format::Kdl => kdl::write(model),
        Format::Featherstone => featherstone::write(model),
        Format::YoubotStore => youbot_store::write(model),
        Format::Dh => dh::write(model),
    }
}
