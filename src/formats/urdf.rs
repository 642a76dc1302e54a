//! Placeholder while the adapter is written (replaced in this session).

use super::FormatError;
use crate::model::Model;

/// Reads a model.
pub fn read(_text: &str) -> Result<Model, FormatError> {
    Err(FormatError::UnknownFormat(
        "urdf adapter not written yet".to_string(),
    ))
}

/// Writes a model.
pub fn write(model: &Model) -> String {
    format!("<robot name=\"{}\"/>", model.name)
}
