//! `fcl check FILE…`.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl check`.
#[derive(clap::Args)]
pub struct Args {
    /// FCL files to check.
    #[arg(required = true)]
    files: Vec<PathBuf>,
}

/// Checks every file; prints diagnostics on stderr; exit 1 on any error.
pub fn run(args: Args) -> ExitCode {
    let mut failed = false;
    for path in &args.files {
        let name = path.display().to_string();
        let src = match std::fs::read_to_string(path) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{name}: error: cannot read file: {e}");
                failed = true;
                continue;
            }
        };
        match fuzzy_dsl::load(&src) {
            Ok((_, warnings)) => {
                eprint!("{}", fuzzy_dsl::diag::render_all(&warnings, &src, &name));
            }
            Err(diags) => {
                eprint!("{}", fuzzy_dsl::diag::render_all(&diags, &src, &name));
                failed = true;
            }
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
