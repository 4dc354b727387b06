//! `fcl dump --json FILE`: the typed model of an FCL file as JSON.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl dump`.
#[derive(clap::Args)]
pub struct Args {
    /// Print the model as JSON (the only format so far).
    #[arg(long)]
    json: bool,
    /// The FCL file.
    file: PathBuf,
}

/// Parses and validates the file, then prints the model as pretty JSON on stdout.
/// Diagnostics go to stderr; exit 1 when the file has errors.
pub fn run(args: Args) -> ExitCode {
    if !args.json {
        eprintln!("fcl dump: say which format: --json");
        return ExitCode::from(2);
    }
    let name = args.file.display().to_string();
    let src = match std::fs::read_to_string(&args.file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{name}: error: cannot read file: {e}");
            return ExitCode::FAILURE;
        }
    };
    match fuzzy_dsl::load(&src) {
        Ok((file, warnings)) => {
            eprint!("{}", fuzzy_dsl::diag::render_all(&warnings, &src, &name));
            match serde_json::to_string_pretty(&file) {
                Ok(json) => {
                    println!("{json}");
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("{name}: error: cannot serialise the model: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(diags) => {
            eprint!("{}", fuzzy_dsl::diag::render_all(&diags, &src, &name));
            ExitCode::FAILURE
        }
    }
}
