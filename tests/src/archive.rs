//! Unpacks a `.fmu` (a zip) and locates its parts the way a master does.

use crate::model_description::{DescriptionError, ModelDescription};
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// Errors unpacking an FMU.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// File system failure.
    #[error("{path}: {source}")]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// The archive is not a readable zip.
    #[error("{path}: not a valid zip archive: {source}")]
    Zip {
        /// The archive.
        path: PathBuf,
        /// The cause.
        source: zip::result::ZipError,
    },
    /// An entry name would escape the target directory or uses a backslash.
    #[error("{archive}: unsafe entry name {entry:?}")]
    UnsafeEntry {
        /// The archive.
        archive: PathBuf,
        /// The offending name.
        entry: String,
    },
    /// A required part is missing.
    #[error("{0}")]
    Missing(String),
    /// modelDescription.xml is unusable.
    #[error(transparent)]
    Description(#[from] DescriptionError),
}

/// An FMU unpacked into a directory.
#[derive(Debug, Clone)]
pub struct UnpackedFmu {
    /// Where it was unpacked.
    pub root: PathBuf,
    /// Its parsed modelDescription.xml.
    pub description: ModelDescription,
    /// `binaries/linux64/<modelIdentifier>.so`.
    pub library: PathBuf,
    /// `resources/` (which may not exist if the FMU ships none).
    pub resources: PathBuf,
}

fn io_err(path: &Path) -> impl FnOnce(io::Error) -> ArchiveError + '_ {
    move |source| ArchiveError::Io {
        path: path.to_owned(),
        source,
    }
}

/// Extracts every entry of `archive` into `dest` (created if needed) and returns the
/// zip entry names. Entries are checked against path traversal and backslashes.
pub fn extract(archive: &Path, dest: &Path) -> Result<Vec<String>, ArchiveError> {
    let file = fs::File::open(archive).map_err(io_err(archive))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|source| ArchiveError::Zip {
        path: archive.to_owned(),
        source,
    })?;
    fs::create_dir_all(dest).map_err(io_err(dest))?;
    let mut names = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|source| ArchiveError::Zip {
            path: archive.to_owned(),
            source,
        })?;
        let name = entry.name().to_owned();
        let unsafe_entry = || ArchiveError::UnsafeEntry {
            archive: archive.to_owned(),
            entry: name.clone(),
        };
        if name.contains('\\') {
            return Err(unsafe_entry());
        }
        let relative = entry.enclosed_name().ok_or_else(unsafe_entry)?;
        let target = dest.join(relative);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io_err(&target))?;
        } else {
            if let Some(parent) = target.parent() {
                fs::create_dir_all(parent).map_err(io_err(parent))?;
            }
            let mut out = fs::File::create(&target).map_err(io_err(&target))?;
            io::copy(&mut entry, &mut out).map_err(io_err(&target))?;
        }
        names.push(name);
    }
    Ok(names)
}

/// Reads an already unpacked FMU directory.
pub fn open_dir(root: &Path) -> Result<UnpackedFmu, ArchiveError> {
    let md_path = root.join("modelDescription.xml");
    let xml = fs::read_to_string(&md_path).map_err(io_err(&md_path))?;
    let description = ModelDescription::parse(&xml)?;
    let id = description.model_identifier().ok_or_else(|| {
        ArchiveError::Missing(format!(
            "{}: no <CoSimulation> element, so no co-simulation binary",
            md_path.display()
        ))
    })?;
    let library = root
        .join("binaries")
        .join("linux64")
        .join(format!("{id}.so"));
    if !library.is_file() {
        return Err(ArchiveError::Missing(format!(
            "{}: modelIdentifier {id:?} names {} but that file is missing",
            md_path.display(),
            library.display()
        )));
    }
    Ok(UnpackedFmu {
        root: root.to_owned(),
        library,
        resources: root.join("resources"),
        description,
    })
}

/// Extracts `archive` into `dest` and reads it.
pub fn unpack(archive: &Path, dest: &Path) -> Result<UnpackedFmu, ArchiveError> {
    if dest.exists() {
        fs::remove_dir_all(dest).map_err(io_err(dest))?;
    }
    extract(archive, dest)?;
    open_dir(dest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn scratch(tag: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("fmihost-archive-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
        let mut zip = zip::ZipWriter::new(fs::File::create(path).unwrap());
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for (name, data) in entries {
            zip.start_file(*name, opts).unwrap();
            zip.write_all(data).unwrap();
        }
        zip.finish().unwrap();
    }

    const MD: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
<CoSimulation modelIdentifier="M"/><ModelVariables/><ModelStructure/></fmiModelDescription>"#;

    #[test]
    fn unpacks_layout_and_finds_the_binary() {
        let dir = scratch("ok");
        let fmu = dir.join("M.fmu");
        write_zip(
            &fmu,
            &[
                ("modelDescription.xml", MD.as_bytes()),
                ("binaries/linux64/M.so", b"not really ELF"),
                ("resources/data.txt", b"hello"),
            ],
        );
        let un = unpack(&fmu, &dir.join("out")).unwrap();
        assert_eq!(un.description.guid, "g");
        assert!(un.library.ends_with("binaries/linux64/M.so"));
        assert_eq!(fs::read(un.resources.join("data.txt")).unwrap(), b"hello");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refuses_traversal_backslashes_and_missing_binary() {
        let dir = scratch("bad");
        let evil = dir.join("evil.fmu");
        write_zip(&evil, &[("../escape.txt", b"x")]);
        assert!(matches!(
            unpack(&evil, &dir.join("o1")),
            Err(ArchiveError::UnsafeEntry { .. })
        ));
        let slash = dir.join("slash.fmu");
        write_zip(&slash, &[("binaries\\linux64\\M.so", b"x")]);
        assert!(matches!(
            unpack(&slash, &dir.join("o2")),
            Err(ArchiveError::UnsafeEntry { .. })
        ));
        let nobin = dir.join("nobin.fmu");
        write_zip(&nobin, &[("modelDescription.xml", MD.as_bytes())]);
        let err = unpack(&nobin, &dir.join("o3")).unwrap_err();
        assert!(err.to_string().contains("M.so"), "{err}");
        let notzip = dir.join("notzip.fmu");
        fs::write(&notzip, b"plain text").unwrap();
        assert!(matches!(
            unpack(&notzip, &dir.join("o4")),
            Err(ArchiveError::Zip { .. })
        ));
        fs::remove_dir_all(&dir).unwrap();
    }
}
