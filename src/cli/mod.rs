//! The subcommands. This is the only layer that prints.

mod rules;

use std::fmt;
use std::io::{self, Write};

use clap::{Parser, Subcommand, ValueEnum};

/// semdyn: rigid-body geometry and dynamics that cannot be silently wrong.
#[derive(Debug, Parser)]
#[command(name = "semdyn", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the semantic rule table (or one rule in full, with its checks and fixes).
    Rules {
        /// A rule ID (e.g. T2); omit for the whole table.
        id: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
}

/// Output format of the tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned plain text.
    Text,
    /// A Markdown table.
    Markdown,
}

/// A failure the CLI reports.
#[derive(Debug)]
pub enum CliError {
    /// No rule has this ID.
    UnknownRule(String),
    /// Writing the output failed.
    Io(io::Error),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::UnknownRule(id) => write!(
                f,
                "no rule {id:?}; `semdyn rules` lists them (IDs such as P2, T2, I1)"
            ),
            CliError::Io(err) => write!(f, "cannot write the output: {err}"),
        }
    }
}

impl From<io::Error> for CliError {
    fn from(err: io::Error) -> Self {
        CliError::Io(err)
    }
}

/// Runs one command, writing its output to `out`.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<(), CliError> {
    match cli.command {
        Command::Rules { id, format } => rules::run(id.as_deref(), format, out),
    }
}
