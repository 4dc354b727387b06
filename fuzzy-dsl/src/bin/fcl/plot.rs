//! `fcl plot`: Write one SVG per variable with its membership functions.

use std::process::ExitCode;

/// Arguments of `fcl plot`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl plot: not available yet");
    ExitCode::from(2)
}
