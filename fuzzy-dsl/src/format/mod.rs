//! The canonical FCL formatter (IEC style) and the fuzzylite-dialect writer.
//!
//! Two writers share one comment-placement engine (module `comments`):
//!
//! * [`format_iec`] prints canonical FCL: upper-case keywords, one item per line,
//!   four-space indentation and a fixed order of sections. It is a pure function of
//!   the model (plus the comments), so formatting is idempotent, and the parser reads
//!   the output back to an equal model (spans aside).
//! * [`format_fuzzylite`] prints what the Debian `fuzzylite` 6 CLI imports with the
//!   same meaning, or explains why a construct has no fuzzylite equivalent.
//!
//! # Canonical form
//!
//! Inside each `FUNCTION_BLOCK`, in this order: `VAR_INPUT`, `VAR_OUTPUT`, `VAR`
//! (each variable keeps its relative order within its section), the `FUZZIFY`
//! blocks, the `DEFUZZIFY` blocks, the `RULEBLOCK`s and the `OPTION`s, all in model
//! order. Because sections are grouped, a file that interleaves input and output
//! declarations comes back with its variables stably sorted by kind; nothing else
//! moves.
//!
//! Membership functions are written with their fuzzylite 6 names and parameter order
//! (`Triangle a b c`, `Bell center width slope`, …): every model variant has exactly
//! one such name, so the written form reads back to the same variant. The IEC forms
//! keep their IEC syntax: a point list is `(x, μ) (x, μ)` (no comma between pairs,
//! which jFuzzyLogic rejects), a singleton is a bare number, jFuzzyLogic weighted
//! singletons are `SINGLETONS (x, μ) …`, and a function is `FUNCTION` followed by
//! its text as written. A fuzzylite height other than 1 is written as the trailing
//! parameter (a point list with a height becomes the equal fuzzylite `Discrete`).
//! Hedges are written in lower case, as fuzzylite spells them; an unlabelled rule
//! is `RULE IF …`.
//!
//! Numbers are written in the shortest form that parses back to the identical
//! `f64` (see [`number`]).
//!
//! # Comments
//!
//! Every comment of [`FclFile::comments`] is written out verbatim. A comment that
//! shares its line with code stays at the end of that item's line; a comment on
//! its own line goes before the item that follows it (or before the `END_…` line
//! of the block it is in). Items move with their comments when the canonical order
//! moves them. When no source text is given, line information is unknown and every
//! comment is placed before the item that follows it.
//!
//! ```
//! use fuzzy_dsl::model::*;
//! let mut file = FclFile::default();
//! file.blocks.push(FunctionBlock { name: "empty".into(), ..Default::default() });
//! let text = fuzzy_dsl::format::format_iec(&file, None);
//! assert_eq!(text, "FUNCTION_BLOCK empty\n\nEND_FUNCTION_BLOCK\n");
//! ```

mod comments;
mod fuzzylite;
mod iec;
mod number;
mod writer;

pub use number::number;

use crate::diag::Diagnostic;
use crate::model::FclFile;

/// The two output dialects of `fcl fmt`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    /// Canonical IEC 61131-7 FCL with the jFuzzyLogic and fuzzylite extensions.
    Iec,
    /// What the fuzzylite 6 `FclImporter` reads.
    Fuzzylite,
}

/// Canonical IEC FCL for `file`.
///
/// `src` is the text `file` was parsed from; it tells which comments share a line
/// with code. Pass `None` for a model built in code.
pub fn format_iec(file: &FclFile, src: Option<&str>) -> String {
    iec::write(file, src)
}

/// `file` in the dialect the fuzzylite 6 FCL importer reads, with the same meaning.
///
/// Fails with one diagnostic per construct that fuzzylite cannot express exactly
/// (local variables, weighted singletons, a singleton input term, options, …), each
/// pointing at the construct.
pub fn format_fuzzylite(file: &FclFile, src: Option<&str>) -> Result<String, Vec<Diagnostic>> {
    fuzzylite::write(file, src)
}

/// Formats `file` in `dialect`.
pub fn format(
    file: &FclFile,
    src: Option<&str>,
    dialect: Dialect,
) -> Result<String, Vec<Diagnostic>> {
    match dialect {
        Dialect::Iec => Ok(format_iec(file, src)),
        Dialect::Fuzzylite => format_fuzzylite(file, src),
    }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_are_shortest_and_exact() {
        assert_eq!(number(3.0), "3");
        assert_eq!(number(0.1), "0.1");
        assert_eq!(number(-0.0), "-0");
        assert_eq!(number(1e-7), "1e-7");
        assert_eq!(number(1.5e300), "1.5e300");
        assert_eq!(number(12345.678), "12345.678");
        assert_eq!(number(f64::NAN), "nan");
        assert_eq!(number(f64::NEG_INFINITY), "-inf");
        for x in [
            0.1 + 0.2,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MAX,
            -2.5e-308,
            9.999e15,
            1e16,
        ] {
            assert_eq!(
                number(x).parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{x}"
            );
        }
    }
}
