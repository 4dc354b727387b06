//! The `rules` String parameter: FCL text, or the name of a rule file.

use std::path::{Path, PathBuf};

/// Why the `rules` parameter gives no FCL text.
#[derive(Debug, thiserror::Error)]
pub enum RulesError {
    /// Neither text nor a file name.
    #[error("rules is empty: give FCL text or a file name")]
    Empty,
    /// A relative file name, and the master gave no resource location.
    #[error("rules file '{0}': the master gave no resource directory to find it in")]
    NoResources(String),
    /// The file cannot be read.
    #[error("rules file {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// Resolves the `rules` parameter: FCL text if it contains `FUNCTION_BLOCK`,
/// else a file name (relative names are looked up in `resources/`).
/// Returns the text and its origin for diagnostics.
pub fn load_rules(
    param: &str,
    resource_dir: Option<&Path>,
) -> Result<(String, String), RulesError> {
    if param.to_ascii_uppercase().contains("FUNCTION_BLOCK") {
        return Ok((param.to_string(), "rules".to_string()));
    }
    let name = param.trim();
    if name.is_empty() {
        return Err(RulesError::Empty);
    }
    let path = if Path::new(name).is_absolute() {
        PathBuf::from(name)
    } else {
        match resource_dir {
            Some(d) => d.join(name),
            None => return Err(RulesError::NoResources(name.to_string())),
        }
    };
    let text = std::fs::read_to_string(&path).map_err(|source| RulesError::Read {
        path: path.clone(),
        source,
    })?;
    Ok((text, name.to_string()))
}
