//! Semantic checks on a parsed [`crate::model::FclFile`]: errors and warnings.

use crate::diag::Diagnostic;
use crate::model::FclFile;

/// Every semantic error and warning in `file`.
pub fn validate(file: &FclFile) -> Vec<Diagnostic> {
    let _ = file;
    Vec::new()
}
