//! `fmu-embed`: the FMI runtime library `libfmu.so`, built from the `fmu` crate
//! when this crate is compiled and embedded in the binary, so that `wmr pack`
//! and `fcl export-fmu` need no file beside them (`cargo install` works).
//!
//! `build.rs` says how it is built. At run time `WMR_FMU_LIB=<file>` replaces
//! the embedded copy (for trying out another build of the library).

use std::borrow::Cow;
use std::path::PathBuf;

/// The file name Cargo gives the library.
pub const LIBRARY_FILE: &str = "libfmu.so";

/// Whether the embedded library was built against glibc 2.17, so that it loads
/// on any Linux distribution of the last decade.
pub const PORTABLE: bool = cfg!(fmu_portable);

/// How the embedded library was built, in words (for `--version`-like output
/// and warnings).
pub const HOW_BUILT: &str = match option_env!("FMU_EMBED_HOW") {
    Some(how) => how,
    None => "not embedded",
};

#[cfg(fmu_embedded)]
static EMBEDDED: Option<&[u8]> = Some(include_bytes!(env!("FMU_EMBED_PATH")));
#[cfg(not(fmu_embedded))]
static EMBEDDED: Option<&[u8]> = None;

/// Why no library can be had.
#[derive(Debug, thiserror::Error)]
pub enum MissingLibrary {
    /// `WMR_FMU_LIB` names a file that cannot be read.
    #[error("WMR_FMU_LIB={path}: {source}")]
    Override {
        /// The path given.
        path: PathBuf,
        /// The read error.
        source: std::io::Error,
    },
    /// Nothing was embedded at build time.
    #[error(
        "this binary was built without the FMI runtime library {LIBRARY_FILE}: \
         at build time it found neither {0}; rebuild from the workspace (cargo install --path wmr), \
         or set WMR_FMU_LIB to a built {LIBRARY_FILE}"
    )]
    NotEmbedded(&'static str),
}

/// The FMI runtime library's bytes: `$WMR_FMU_LIB` when set, else the copy
/// embedded at build time.
pub fn library() -> Result<Cow<'static, [u8]>, MissingLibrary> {
    if let Some(path) = std::env::var_os("WMR_FMU_LIB") {
        let path = PathBuf::from(path);
        return std::fs::read(&path)
            .map(Cow::Owned)
            .map_err(|source| MissingLibrary::Override { path, source });
    }
    EMBEDDED
        .map(Cow::Borrowed)
        .ok_or(MissingLibrary::NotEmbedded(
            match option_env!("FMU_EMBED_MISSING") {
                Some(what) => what,
                None => "the fmu crate's sources nor WMR_FMU_LIB",
            },
        ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_library_is_an_elf_shared_object_exporting_fmi2() {
        let lib = EMBEDDED.expect("built inside the workspace, so embedded");
        assert_eq!(&lib[..4], b"\x7fELF", "an ELF file");
        // e_type at offset 16: ET_DYN (3), a shared object.
        assert_eq!(u16::from_le_bytes([lib[16], lib[17]]), 3);
        let has = |name: &[u8]| lib.windows(name.len()).any(|w| w == name);
        assert!(has(b"fmi2Instantiate") && has(b"fmi2DoStep"));
    }
}
