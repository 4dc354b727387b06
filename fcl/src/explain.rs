//! `fcl explain FILE`: which defuzzification route the engine takes for
//! each output, and why.

use fuzzy_dsl::{Engine, EngineOptions};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl explain`.
#[derive(clap::Args)]
pub struct Args {
    /// FCL file to explain.
    file: PathBuf,
    /// Function block to explain (default: the first in the file).
    #[arg(long)]
    block: Option<String>,
    /// Explain the engine as compiled with fuzzylite's sampling resolution.
    #[arg(long)]
    resolution: Option<usize>,
}

/// Prints `output: route (reason)` per output; exit 1 when the file does
/// not compile.
pub fn run(args: Args) -> ExitCode {
    let name = args.file.display().to_string();
    let src = match std::fs::read_to_string(&args.file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{name}: error: cannot read file: {e}");
            return ExitCode::FAILURE;
        }
    };
    let opts = EngineOptions {
        resolution: args.resolution,
        block: args.block,
    };
    let engine = match Engine::from_fcl_with(&src, &opts) {
        Ok(e) => e,
        Err(diags) => {
            eprint!("{}", fuzzy_dsl::diag::render_all(&diags, &src, &name));
            return ExitCode::FAILURE;
        }
    };
    print!("{}", explain(&engine));
    ExitCode::SUCCESS
}

/// One line per output: `name: route (reason)`.
fn explain(engine: &Engine) -> String {
    let mut out = String::new();
    for (k, output) in engine.output_names().iter().enumerate() {
        if let Some((route, why)) = engine.route_of(k) {
            out.push_str(&format!("{output}: {route} ({why})\n"));
        }
    }
    out
}
