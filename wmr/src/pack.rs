//! `wmr pack`: Write the six FMUs and Robot.ssp into a directory.

use std::process::ExitCode;

/// Arguments of `wmr pack`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("wmr pack: not available yet");
    ExitCode::from(2)
}
