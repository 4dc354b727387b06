//! `wmr`: simulate robot scenarios, pack FMUs and reproduce the paper.
//!
//! With no subcommand it runs `wmr paper`, the default job. Each subcommand lives in
//! its own module with its `Args` and `run`.

mod export_fmu;
mod fmu_library;
mod pack;
mod paper;
mod simulate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Wheeled mobile robot simulation and FMU packaging.
#[derive(Parser)]
#[command(name = "wmr", version, about, args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand: the options of `wmr paper` (e.g. `--out DIR`).
    #[command(flatten)]
    paper: paper::Args,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate a scenario file: metrics (--json), figure (--svg), time series (--csv).
    Simulate(simulate::Args),
    /// Write the six FMUs and Robot.ssp into a directory.
    Pack(pack::Args),
    /// Turn an FCL file into a FuzzyController FMU (used by `fcl export-fmu`).
    ExportFmu(export_fmu::Args),
    /// Reproduce the paper: run figs 15-20, pack the FMUs, write out/report.html (the default job).
    Paper(paper::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Some(Command::Simulate(args)) => simulate::run(args),
        Some(Command::Pack(args)) => pack::run(args),
        Some(Command::ExportFmu(args)) => export_fmu::run(args),
        Some(Command::Paper(args)) => paper::run(args),
        None => paper::run(cli.paper),
    }
}
