//! `fcl export-fmu` and `wmr export-fmu`: any valid FCL file as a
//! FuzzyController FMU.

use crate::archive::{identifier, write_fmu};
use crate::error::PackError;
use std::path::Path;

/// Writes `output` as a FuzzyController FMU of the FCL text `text`, read from
/// `shown` (the path the user gave, for diagnostics and the resource name).
///
/// The model name (`modelName`, `modelIdentifier`) defaults to the output
/// file's stem. An invalid FCL file is refused with its diagnostics rendered
/// against `shown`, and no FMU is written.
pub fn export_fcl(
    text: &str,
    shown: &Path,
    output: &Path,
    model_name: Option<&str>,
    library: &[u8],
) -> Result<(), PackError> {
    let name = match model_name {
        Some(n) => identifier(n)?,
        None => {
            let stem = output
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            identifier(&stem).map_err(|e| PackError::NameFromStem(Box::new(e)))?
        }
    };
    let file_name = shown
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "rules.fcl".into());
    let file_name = if file_name.to_ascii_lowercase().ends_with(".fcl") {
        file_name
    } else {
        format!("{file_name}.fcl")
    };
    let shown_text = shown.display().to_string();
    let info = fmu::models::fuzzy_controller::info(&name, &file_name, text).map_err(|diags| {
        // Render against the path the user gave, not the resource name.
        let again = fuzzy_dsl::Engine::from_fcl(text)
            .err()
            .map(|d| fuzzy_dsl::diag::render_all(&d, text, &shown_text));
        PackError::InvalidFcl {
            path: shown_text.clone(),
            diagnostics: again.unwrap_or_else(|| diags.to_string()),
        }
    })?;
    write_fmu(output, &info, &name, library)
}
