//! `fcl export-fmu`: Turn an FCL file into an FMI 2.0 co-simulation FMU.

use std::process::ExitCode;

/// Arguments of `fcl export-fmu`.
#[derive(clap::Args)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("fcl export-fmu: not available yet");
    ExitCode::from(2)
}
