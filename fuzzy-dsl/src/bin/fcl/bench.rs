//! `fcl bench`: Benchmark evaluation: ns per evaluation and evaluations per second.

use std::process::ExitCode;

/// Arguments of `fcl bench`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl bench: not available yet");
    ExitCode::from(2)
}
