//! `wmr export-fmu RULES.fcl -o NAME.fmu [--model-name NAME]`: turn any valid
//! FCL file into a FuzzyController FMU. `fcl export-fmu` runs this command.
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
    let name = match model_name {
        Some(n) => fmu_pack::identifier(n).map_err(|e| e.to_string())?,
        None => {
            let stem = output
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            fmu_pack::identifier(&stem).map_err(|e| format!("{e}; pass --model-name"))?
        }
    };
    let file_name = rules
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "rules.fcl".into());
    let file_name = if file_name.to_ascii_lowercase().ends_with(".fcl") {
        file_name
    } else {
        format!("{file_name}.fcl")
    };
    let shown = rules.display().to_string();
    let info = fmu::models::fuzzy_controller::info(&name, &file_name, &text).map_err(|diags| {
        // Render against the path the user gave, not the resource name.
        let again = fuzzy_dsl::Engine::from_fcl(&text)
            .err()
            .map(|d| fuzzy_dsl::diag::render_all(&d, &text, &shown));
        format!(
            "{} is not a valid FCL file:\n{}",
            shown,
            again.unwrap_or_else(|| diags.to_string())
        )
    })?;
    let lib = crate::fmu_library::library_bytes()?;
    fmu_pack::write_fmu(output, &info, &name, &lib).map_err(|e| e.to_string())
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
