//! `wmr pack`: write the six FMUs and Robot.ssp into a directory.
//!
//! The FMUs all carry a copy of the one FMI library built from the `fmu` crate
//! (`libfmu.so`), renamed to `binaries/linux64/<modelIdentifier>.so`. It is
//! embedded in this executable at build time (crate `fmu-embed`), so `wmr`
//! needs no file beside it; `$WMR_FMU_LIB` replaces it at run time.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wmr pack`.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created if missing).
    #[arg(long, default_value = "out/fmu")]
    pub out: PathBuf,
    /// Followers of the Formation FMU: `follower[1]` … `follower[N]`, in a V behind
    /// the leader (1: fig 19's formation).
    #[arg(long, default_value_t = 1, value_parser = parse_followers)]
    pub followers: usize,
}

fn parse_followers(s: &str) -> Result<usize, String> {
    let n: usize = s.parse().map_err(|e| format!("{e}"))?;
    fmu::models::formation_fmu::check_followers(n).map_err(|e| e.to_string())
}

/// Packs everything into `out` (the Formation with `followers` followers);
/// returns the files written.
pub fn pack(out: &std::path::Path, followers: usize) -> Result<Vec<PathBuf>, String> {
    let lib = fmu_embed::library().map_err(|e| e.to_string())?;
    warn_if_not_portable();
    fmu_pack::pack_all_with(out, &lib, followers).map_err(|e| e.to_string())
}

/// Says on stderr when the embedded library needs the build machine's glibc.
pub fn warn_if_not_portable() {
    if !fmu_embed::PORTABLE && std::env::var_os("WMR_FMU_LIB").is_none() {
        eprintln!(
            "wmr: note: the FMUs' library was {}; they need this machine's glibc or newer \
             (install cargo-zigbuild and ziglang, then rebuild, for FMUs that load on glibc 2.17)",
            fmu_embed::HOW_BUILT
        );
    }
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    match pack(&args.out, args.followers) {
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
