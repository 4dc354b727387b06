//! `fcl fmt [--write | --check] [--dialect iec|fuzzylite] FILE…`.

use fuzzy_dsl::format::{self, Dialect};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Output dialect of `fcl fmt`.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum DialectArg {
    /// Canonical IEC 61131-7 FCL.
    Iec,
    /// What the fuzzylite 6 CLI imports with the same meaning.
    Fuzzylite,
}

/// Arguments of `fcl fmt`.
#[derive(clap::Args)]
pub struct Args {
    /// Rewrite each file in place instead of printing it.
    #[arg(long, conflicts_with = "check")]
    write: bool,
    /// Print nothing; exit 1 and name each file that is not formatted.
    #[arg(long)]
    check: bool,
    /// The dialect to write.
    #[arg(long, value_enum, default_value = "iec")]
    dialect: DialectArg,
    /// FCL files to format.
    #[arg(required = true)]
    files: Vec<PathBuf>,
}

/// Formats every file; exit 1 on any error or, with `--check`, any unformatted file.
pub fn run(args: Args) -> ExitCode {
    let dialect = match args.dialect {
        DialectArg::Iec => Dialect::Iec,
        DialectArg::Fuzzylite => Dialect::Fuzzylite,
    };
    let mut failed = false;
    for path in &args.files {
        match format_file(path, dialect) {
            Err(message) => {
                eprint!("{message}");
                failed = true;
            }
            Ok((src, formatted)) => {
                if args.check {
                    if src != formatted {
                        eprintln!("{}: not formatted", path.display());
                        failed = true;
                    }
                } else if args.write {
                    if src != formatted {
                        if let Err(e) = std::fs::write(path, &formatted) {
                            eprintln!("{}: error: cannot write file: {e}", path.display());
                            failed = true;
                        }
                    }
                } else {
                    print!("{formatted}");
                }
            }
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// The source text and its formatted form, or the rendered diagnostics.
fn format_file(path: &Path, dialect: Dialect) -> Result<(String, String), String> {
    let name = path.display().to_string();
    let src = std::fs::read_to_string(path)
        .map_err(|e| format!("{name}: error: cannot read file: {e}\n"))?;
    let render = |diags: &[fuzzy_dsl::Diagnostic]| fuzzy_dsl::diag::render_all(diags, &src, &name);
    let file = match dialect {
        // Layout does not need a valid model, only a parsable one.
        Dialect::Iec => fuzzy_dsl::parse::parse(&src).map_err(|d| render(&d))?,
        // Another engine must give the file the same meaning, so it must be valid.
        Dialect::Fuzzylite => fuzzy_dsl::load(&src).map_err(|d| render(&d))?.0,
    };
    let formatted = format::format(&file, Some(&src), dialect).map_err(|d| render(&d))?;
    Ok((src, formatted))
}
