//! The `semdyn` command-line tool. See `semdyn --help`.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args, &mut std::io::stdout().lock()) {
        Ok(code) => ExitCode::from(code),
        Err(err) => {
            eprintln!("semdyn: {err}");
            ExitCode::from(err.exit_code())
        }
    }
}
