//! Placeholder while the adapter is written (replaced in this session).

use super::FormatError;
use crate::model::Model;

/// Reads a model.
pub fn read(_text: &str) -> Result<Model, FormatError> {
    Err(FormatError::UnknownFormat(
        "featherstone adapter not written yet".to_string(),
    ))
}

/// Writes a model.
pub fn write(model: &Model) -> Result<String, FormatError> {
    Err(FormatError::Unrepresentable {
        model: model.name.clone(),
        format: "featherstone",
        reason: "not written yet".to_string(),
    })
}
