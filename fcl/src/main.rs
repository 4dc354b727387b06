//! `fcl`: check, format, dump, evaluate, explain and benchmark FCL rule files.
//!
//! Each subcommand lives in its own module with its `Args` and `run`.

mod bench;
mod check;
mod dump;
mod eval;
mod explain;
mod export_fmu;
mod fmt;
mod plot;
mod surface;
mod svg;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// FCL (IEC 61131-7 Fuzzy Control Language) tools.
#[derive(Parser)]
#[command(name = "fcl", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check FCL files: diagnostics on stderr, exit 1 on any error.
    Check(check::Args),
    /// Print the typed model of an FCL file as JSON.
    Dump(dump::Args),
    /// Print canonical FCL; --write rewrites, --check exits 1 if not formatted.
    Fmt(fmt::Args),
    /// Evaluate an FCL file on a table of inputs (fuzzylite .fld format).
    Eval(eval::Args),
    /// Print the defuzzification route the engine takes for each output.
    Explain(explain::Args),
    /// Benchmark evaluation: ns per evaluation and evaluations per second.
    Bench(bench::Args),
    /// Turn an FCL file into an FMI 2.0 co-simulation FMU.
    ExportFmu(export_fmu::Args),
    /// Write one SVG per variable with its membership functions.
    Plot(plot::Args),
    /// Write a control-surface heat map as SVG.
    Surface(surface::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Check(args) => check::run(args),
        Command::Dump(args) => dump::run(args),
        Command::Fmt(args) => fmt::run(args),
        Command::Eval(args) => eval::run(args),
        Command::Explain(args) => explain::run(args),
        Command::Bench(args) => bench::run(args),
        Command::ExportFmu(args) => export_fmu::run(args),
        Command::Plot(args) => plot::run(args),
        Command::Surface(args) => surface::run(args),
    }
}
