//! Writing `.fmu` archives: modelDescription.xml at the root,
//! `binaries/linux64/<modelIdentifier>.so`, `resources/` and
//! `documentation/index.html`.

use crate::documentation::documentation;
use crate::error::PackError;
use crate::model_description::model_description;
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

/// Fixed metadata for every entry, so that the same input gives the same archive.
fn options() -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(
            zip::DateTime::from_date_and_time(2024, 1, 1, 0, 0, 0).unwrap_or_default(),
        )
        .unix_permissions(0o644)
}

/// Writes `path` as an FMU of `info` with the given model identifier, whose
/// binary is `library` (the bytes of `libfmu.so`).
pub fn write_fmu(
    path: &Path,
    info: &ModelInfo,
    model_identifier: &str,
    library: &[u8],
) -> Result<(), PackError> {
    identifier(model_identifier)?;
    let tmp = path.with_extension("fmu.tmp");
    let (err, io) = (PackError::zip(path), PackError::io(path));
    let file = File::create(&tmp).map_err(&io)?;
    let mut z = zip::ZipWriter::new(file);
    let o = options();
    z.start_file("modelDescription.xml", o).map_err(&err)?;
    z.write_all(model_description(info, model_identifier).as_bytes())
        .map_err(&io)?;
    z.add_directory("binaries/", o).map_err(&err)?;
    z.add_directory("binaries/linux64/", o).map_err(&err)?;
    z.start_file(
        format!("binaries/linux64/{model_identifier}.so"),
        o.unix_permissions(0o755),
    )
    .map_err(&err)?;
    z.write_all(library).map_err(&io)?;
    z.add_directory("resources/", o).map_err(&err)?;
    for (name, data) in &info.resources {
        z.start_file(format!("resources/{name}"), o).map_err(&err)?;
        z.write_all(data).map_err(&io)?;
    }
    z.add_directory("documentation/", o).map_err(&err)?;
    z.start_file("documentation/index.html", o).map_err(&err)?;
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
