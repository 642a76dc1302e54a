//! `semdyn convert`: read any format into the canonical model, write another.

use std::io::Write;
use std::path::Path;

use semdyn::formats::{Format, write};

use super::{CliError, load};

pub fn run(
    path: &Path,
    from: Option<Format>,
    to: Format,
    output: Option<&Path>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let model = load(path, from)?;
    let text = write(&model, to).map_err(CliError::Convert)?;
    match output {
        Some(file) => std::fs::write(file, text)?,
        None => out.write_all(text.as_bytes())?,
    }
    Ok(())
}
