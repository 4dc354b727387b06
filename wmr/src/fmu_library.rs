//! Where `wmr` gets the bytes of the FMI library (`libfmu.so`) it packs into
//! every FMU: `$WMR_FMU_LIB` if set, else the newest of the copies next to this
//! executable, in its `deps/` folder, or in its parent (Cargo puts the library of
//! a dependency in `target/<profile>/deps/`, and that of a selected package in
//! `target/<profile>/`).

use std::path::{Path, PathBuf};

/// The file name of the shared library Cargo builds from the `fmu` crate.
const LIBRARY_FILE: &str = "libfmu.so";

fn find_library(exe: &Path) -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("WMR_FMU_LIB") {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(format!("WMR_FMU_LIB={} is not a file", p.display()))
        };
    }
    let dir = exe.parent().unwrap_or(Path::new("."));
    let mut candidates = vec![dir.join(LIBRARY_FILE), dir.join("deps").join(LIBRARY_FILE)];
    if let Some(up) = dir.parent() {
        candidates.push(up.join(LIBRARY_FILE));
    }
    candidates
        .iter()
        .filter_map(|p| {
            let t = std::fs::metadata(p).and_then(|m| m.modified()).ok()?;
            Some((t, p.clone()))
        })
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            format!(
                "cannot find {LIBRARY_FILE} next to {} (looked in {}); build it with \
                 `cargo build --release -p fmu` or set WMR_FMU_LIB",
                exe.display(),
                candidates
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
}

/// The bytes of `libfmu.so`.
pub fn library_bytes() -> Result<Vec<u8>, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate wmr: {e}"))?;
    let lib = find_library(&exe)?;
    std::fs::read(&lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))
}
