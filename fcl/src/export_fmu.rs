//! `fcl export-fmu RULES.fcl -o NAME.fmu [--model-name NAME]`: turn an FCL file
//! into an FMI 2.0 co-simulation FMU (a FuzzyController).
//!
//! The FMI runtime library is embedded in `fcl` at build time (crate
//! `fmu-embed`), so this works from an installed binary with nothing beside
//! it; `$WMR_FMU_LIB` replaces the embedded copy at run time.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl export-fmu` (the same as `wmr export-fmu`).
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

fn export(args: &Args) -> Result<(), String> {
    let text = std::fs::read_to_string(&args.rules)
        .map_err(|e| format!("cannot read {}: {e}", args.rules.display()))?;
    let lib = fmu_embed::library().map_err(|e| e.to_string())?;
    if !fmu_embed::PORTABLE && std::env::var_os("WMR_FMU_LIB").is_none() {
        eprintln!(
            "fcl: note: the FMU's library was {}; it needs this machine's glibc or newer",
            fmu_embed::HOW_BUILT
        );
    }
    fmu_pack::export_fcl(
        &text,
        &args.rules,
        &args.output,
        args.model_name.as_deref(),
        &lib,
    )
    .map_err(|e| e.to_string())
}

/// Runs the command: exit 0 with the FMU's path on stdout, 1 on any error.
pub fn run(args: Args) -> ExitCode {
    match export(&args) {
        Ok(()) => {
            println!("{}", args.output.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fcl export-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
