//! `wmr paper`: Reproduce the paper: run figs 15-20, pack the FMUs, write out/report.html (the default job).

use std::process::ExitCode;

/// Arguments of `wmr paper`.
#[derive(clap::Args, Default)]
pub struct Args {
    /// Arguments (not defined yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let _ = args.rest;
    eprintln!("wmr paper: not available yet");
    ExitCode::from(2)
}
