//! The identity options of every command that brings an arm up over EtherCAT
//! (`--identity FILE`, `--any-identity`), and the hint a refused identity gets.

use std::path::PathBuf;

use semdyn::bus::{ArmIdentity, BusError};
use semdyn::session::arm::SessionError;

use super::CliError;

/// The identity an arm on `--bus ethercat` must have.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct IdentityArgs {
    /// The arm's identity file (TOML: vendor, power board and joint product and
    /// revision; `semdyn probe --write-identity FILE` writes it from a real arm).
    /// Default: the emulated arm's placeholder identity, which a real arm does not
    /// have (no public source gives the youBot's), so a real arm is refused until
    /// its identity is pinned.
    #[arg(long, conflicts_with = "any_identity")]
    pub identity: Option<PathBuf>,
    /// Accept any identity: check the devices' names only, as the drivers do.
    #[arg(long)]
    pub any_identity: bool,
}

impl IdentityArgs {
    /// The identity to enforce (`None`: names only).
    ///
    /// # Errors
    /// [`CliError::Device`] when the identity file cannot be read.
    pub fn expected(&self) -> Result<Option<ArmIdentity>, CliError> {
        if self.any_identity {
            return Ok(None);
        }
        match &self.identity {
            None => Ok(Some(ArmIdentity::emulated())),
            Some(path) => {
                let text = std::fs::read_to_string(path)
                    .map_err(|e| CliError::device(path.display().to_string(), e))?;
                ArmIdentity::from_toml(&text)
                    .map(Some)
                    .map_err(|e| CliError::device(path.display().to_string(), e))
            }
        }
    }
}

/// What fixes a refused identity.
pub const IDENTITY_HINT: &str = "`semdyn probe --bus ethercat --iface IF` shows what is on the bus; pin the arm's identity with `--write-identity FILE` and pass `--identity FILE`, or pass `--any-identity` to check names only";

/// A session error with [`IDENTITY_HINT`] when the bring-up refused the identity.
pub fn session_error(what: &str, e: SessionError) -> CliError {
    let refused = matches!(
        &e,
        SessionError::Bus {
            source: BusError::Identity { .. },
            ..
        }
    );
    let error = CliError::device(what, e);
    if refused {
        error.with_hint(IDENTITY_HINT)
    } else {
        error
    }
}
