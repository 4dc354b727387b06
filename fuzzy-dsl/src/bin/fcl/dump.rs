//! `fcl dump`: Print the typed model of an FCL file as JSON.

use std::process::ExitCode;

/// Arguments of `fcl dump`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl dump: not available yet");
    ExitCode::from(2)
}
