//! `wmr export-fmu`: Turn an FCL file into a FuzzyController FMU (used by `fcl export-fmu`).

use std::process::ExitCode;

/// Arguments of `wmr export-fmu`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("wmr export-fmu: not available yet");
    ExitCode::from(2)
}
