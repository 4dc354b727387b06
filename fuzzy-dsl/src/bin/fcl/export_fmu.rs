//! `fcl export-fmu RULES.fcl -o NAME.fmu [--model-name NAME]`: turn an FCL file
//! into an FMI 2.0 co-simulation FMU.
//!
//! The FMU layer lives in the `fmu` crate, which depends on this crate, so `fcl`
//! cannot link it. Instead this command runs the `wmr` executable that Cargo
//! builds next to `fcl` (`target/<profile>/wmr`), as `wmr export-fmu` with the
//! same arguments, and passes its output and exit code through. `$WMR_EXE`
//! overrides where `wmr` is looked for.

use std::path::PathBuf;
use std::process::{Command, ExitCode};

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

fn wmr_exe() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("WMR_EXE") {
        return Ok(PathBuf::from(p));
    }
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate fcl: {e}"))?;
    let dir = exe.parent().map(PathBuf::from).unwrap_or_default();
    let wmr = dir.join("wmr");
    if wmr.is_file() {
        Ok(wmr)
    } else {
        Err(format!(
            "`fcl export-fmu` needs the `wmr` executable next to fcl, at {}; build it with \
             `cargo build --release -p wmr` (or set WMR_EXE)",
            wmr.display()
        ))
    }
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let wmr = match wmr_exe() {
        Ok(w) => w,
        Err(e) => {
            eprintln!("fcl export-fmu: {e}");
            return ExitCode::from(2);
        }
    };
    let mut cmd = Command::new(&wmr);
    cmd.arg("export-fmu")
        .arg(&args.rules)
        .arg("-o")
        .arg(&args.output);
    if let Some(n) = &args.model_name {
        cmd.arg("--model-name").arg(n);
    }
    match cmd.status() {
        Ok(s) => match s.code() {
            Some(0) => ExitCode::SUCCESS,
            Some(c) => ExitCode::from(u8::try_from(c).unwrap_or(1)),
            None => ExitCode::FAILURE,
        },
        Err(e) => {
            eprintln!("fcl export-fmu: cannot run {}: {e}", wmr.display());
            ExitCode::from(2)
        }
    }
}
