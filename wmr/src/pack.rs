//! `wmr pack`: write the six FMUs and Robot.ssp into a directory.
//!
//! The FMUs all carry a copy of the one FMI library built from the `fmu` crate
//! (`libfmu.so`), renamed to `binaries/linux64/<modelIdentifier>.so`. It is found
//! next to this executable (Cargo builds it into `target/<profile>/deps/` as part
//! of building `wmr`), or at `$WMR_FMU_LIB`.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wmr pack`.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created if missing).
    #[arg(long, default_value = "out/fmu")]
    pub out: PathBuf,
}

/// Packs everything into `out`; returns the files written.
pub fn pack(out: &std::path::Path) -> Result<Vec<PathBuf>, String> {
    let lib = crate::fmu_library::library_bytes()?;
    fmu_pack::pack_all(out, &lib).map_err(|e| e.to_string())
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    match pack(&args.out) {
        Ok(files) => {
            for f in files {
                println!("{}", f.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("wmr pack: {e}");
            ExitCode::FAILURE
        }
    }
}
