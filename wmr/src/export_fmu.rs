//! `wmr export-fmu RULES.fcl -o NAME.fmu [--model-name NAME]`: turn any valid
//! FCL file into a FuzzyController FMU (the same as `fcl export-fmu`).
//!
//! The model name defaults to the output file's stem; it is the FMU's
//! `modelName` and `modelIdentifier` (so `binaries/linux64/<NAME>.so`). An
//! invalid FCL file is refused with its diagnostics, and no FMU is written.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `wmr export-fmu`.
#[derive(clap::Args)]
pub struct Args {
    /// The FCL rule file.
    pub rules: PathBuf,
    /// The FMU to write.
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// modelName and modelIdentifier (default: the output file's stem).
    #[arg(long)]
    pub model_name: Option<String>,
}

/// Exports `rules` to `output`.
pub fn export(rules: &Path, output: &Path, model_name: Option<&str>) -> Result<(), String> {
    let text = std::fs::read_to_string(rules)
        .map_err(|e| format!("cannot read {}: {e}", rules.display()))?;
    let lib = fmu_embed::library().map_err(|e| e.to_string())?;
    crate::pack::warn_if_not_portable();
    fmu_pack::export_fcl(&text, rules, output, model_name, &lib).map_err(|e| e.to_string())
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    match export(&args.rules, &args.output, args.model_name.as_deref()) {
        Ok(()) => {
            println!("{}", args.output.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("wmr export-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
