//! `wmr simulate`: Simulate a scenario file: metrics (--json), figure (--svg), time series (--csv).

use std::process::ExitCode;

/// Arguments of `wmr simulate`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("wmr simulate: not available yet");
    ExitCode::from(2)
}
