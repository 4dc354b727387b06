//! Text to validated model in one call: [`load`] = [`parse`](crate::parse::parse)
//! then [`validate`](crate::validate::validate).

use crate::diag::Diagnostic;
use crate::model::FclFile;
use crate::{parse, validate};

/// Parses and validates `src`.
///
/// On success returns the model and the warnings; on failure returns every error
/// (and warning) found, so a caller can report them all in one run.
pub fn load(src: &str) -> Result<(FclFile, Vec<Diagnostic>), Vec<Diagnostic>> {
    let file = parse::parse(src)?;
    let diags = validate::validate(&file);
    if diags.iter().any(Diagnostic::is_error) {
        Err(diags)
    } else {
        Ok((file, diags))
    }
}
