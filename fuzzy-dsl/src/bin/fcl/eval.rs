//! `fcl eval`: Evaluate an FCL file on a table of inputs (fuzzylite .fld format).

use std::process::ExitCode;

/// Arguments of `fcl eval`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl eval: not available yet");
    ExitCode::from(2)
}
