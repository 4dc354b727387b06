//! FCL text → [`crate::model`]: the pest grammar in `fcl.pest` and the lowering.

use crate::diag::Diagnostic;
use crate::model::{FclFile, Span};

/// Parses FCL source into the typed model. Syntax errors come back as diagnostics.
pub fn parse(src: &str) -> Result<FclFile, Vec<Diagnostic>> {
    let _ = src;
    Err(vec![Diagnostic::error(
        "the FCL parser is not built yet",
        Span::new(0, 0),
    )])
}
