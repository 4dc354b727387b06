//! `fcl fmt`: Print canonical FCL; --write rewrites, --check exits 1 if not formatted.

use std::process::ExitCode;

/// Arguments of `fcl fmt`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl fmt: not available yet");
    ExitCode::from(2)
}
