//! `fcl`: check, format, dump, evaluate and benchmark FCL rule files.

mod check;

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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Check(args) => check::run(args),
    }
}
