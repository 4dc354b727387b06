//! Writing `.fmu` archives: modelDescription.xml at the root,
//! `binaries/linux64/<modelIdentifier>.so`, `resources/` and
//! `documentation/index.html`.

use crate::documentation::documentation;
use crate::error::PackError;
use crate::model_description::model_description_at;
use crate::stamp::{zip_time, Stamp};
use fmu::meta::ModelInfo;
use std::fs::File;
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;

/// A model identifier made from `name`: a C identifier (letters, digits, `_`).
pub fn identifier(name: &str) -> Result<String, PackError> {
    let ok = !name.is_empty()
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !name.starts_with(|c: char| c.is_ascii_digit());
    if ok {
        Ok(name.to_string())
    } else {
        Err(PackError::Identifier(name.to_string()))
    }
}

/// The mode of every folder entry: `drwxr-xr-x`, so that any user who unzips
/// the archive can enter it.
pub const DIR_MODE: u32 = 0o755;
/// The mode of every file entry, the binary included: `-rw-r--r--` (a shared
/// library is mapped by the loader, not executed, and needs no execute bit).
pub const FILE_MODE: u32 = 0o644;

/// The options of every file entry: deflated, [`FILE_MODE`], dated by `stamp`
/// (see [`crate::stamp`]), so that the same input gives the same archive.
pub(crate) fn file_options(stamp: Option<Stamp>) -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip_time(stamp))
        .unix_permissions(FILE_MODE)
}

/// The options of every folder entry: [`DIR_MODE`], dated by `stamp`.
pub(crate) fn dir_options(stamp: Option<Stamp>) -> SimpleFileOptions {
    file_options(stamp).unix_permissions(DIR_MODE)
}

/// Writes `path` as an FMU of `info` with the given model identifier, whose
/// binary is `library` (the bytes of `libfmu.so`), dated by `SOURCE_DATE_EPOCH`
/// when it is set (see [`crate::stamp`]).
pub fn write_fmu(
    path: &Path,
    info: &ModelInfo,
    model_identifier: &str,
    library: &[u8],
) -> Result<(), PackError> {
    write_fmu_dated(path, info, model_identifier, library, Stamp::from_env()?)
}

/// [`write_fmu`] with the date given: `None` writes an undated FMU.
pub fn write_fmu_dated(
    path: &Path,
    info: &ModelInfo,
    model_identifier: &str,
    library: &[u8],
    stamp: Option<Stamp>,
) -> Result<(), PackError> {
    identifier(model_identifier)?;
    let tmp = path.with_extension("fmu.tmp");
    let (err, io) = (PackError::zip(path), PackError::io(path));
    let file = File::create(&tmp).map_err(&io)?;
    let mut z = zip::ZipWriter::new(file);
    let (f, d) = (file_options(stamp), dir_options(stamp));
    z.start_file("modelDescription.xml", f).map_err(&err)?;
    z.write_all(model_description_at(info, model_identifier, stamp).as_bytes())
        .map_err(&io)?;
    z.add_directory("binaries/", d).map_err(&err)?;
    z.add_directory("binaries/linux64/", d).map_err(&err)?;
    z.start_file(format!("binaries/linux64/{model_identifier}.so"), f)
        .map_err(&err)?;
    z.write_all(library).map_err(&io)?;
    // No empty folder: resources/ only when the model ships files.
    if !info.resources.is_empty() {
        z.add_directory("resources/", d).map_err(&err)?;
    }
    for (name, data) in &info.resources {
        z.start_file(format!("resources/{name}"), f).map_err(&err)?;
        z.write_all(data).map_err(&io)?;
    }
    z.add_directory("documentation/", d).map_err(&err)?;
    z.start_file("documentation/index.html", f).map_err(&err)?;
    z.write_all(documentation(info).as_bytes()).map_err(&io)?;
    z.finish().map_err(&err)?;
    std::fs::rename(&tmp, path).map_err(&io)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn identifiers_are_c_identifiers() {
        assert_eq!(super::identifier("Robot_2").unwrap(), "Robot_2");
        for bad in ["", "2Robot", "my-robot", "a b"] {
            let e = super::identifier(bad).unwrap_err().to_string();
            assert!(e.contains("is not a C identifier"), "{e}");
        }
    }
}
