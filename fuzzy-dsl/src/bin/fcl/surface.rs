//! `fcl surface`: Write a control-surface heat map as SVG.

use std::process::ExitCode;

/// Arguments of `fcl surface`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl surface: not available yet");
    ExitCode::from(2)
}
