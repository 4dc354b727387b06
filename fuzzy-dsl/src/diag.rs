//! Diagnostics as data, rendered in one place.
//!
//! A [`Diagnostic`] is a severity, a message, a primary [`Span`] and optional notes.
//! [`Diagnostic::render`] turns it into `file:line:col: error: message`, followed
//! by the source line and a caret under the offending text.

use crate::model::Span;
use crate::span::floor_char;
pub use crate::span::line_col;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Severity {
    /// The file cannot be used.
    Error,
    /// The file works but probably not as intended.
    Warning,
}

/// One message about a source file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong, in words a user knows.
    pub message: String,
    /// Where (byte offsets into the source).
    pub span: Span,
    /// Extra lines printed after the caret, e.g. `help: did you mean …`.
    pub notes: Vec<String>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(message: impl Into<String>, span: Span) -> Self {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            span,
            notes: Vec::new(),
        }
    }

    /// A warning at `span`.
    pub fn warning(message: impl Into<String>, span: Span) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            message: message.into(),
            span,
            notes: Vec::new(),
        }
    }

    /// Adds a note line.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// Whether this is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// 1-based line and column (in characters) of the span start within `src`.
    pub fn line_col(&self, src: &str) -> (usize, usize) {
        line_col(src, self.span.start)
    }

    /// Renders as `file:line:col: error: message`, the source line and a caret.
    pub fn render(&self, src: &str, file_name: &str) -> String {
        let (line, col) = self.line_col(src);
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let mut out = format!("{file_name}:{line}:{col}: {kind}: {}\n", self.message);
        let start = self.span.start.min(src.len());
        let line_start = src[..floor_char(src, start)]
            .rfind('\n')
            .map_or(0, |i| i + 1);
        let line_end = src[line_start..]
            .find('\n')
            .map_or(src.len(), |i| line_start + i);
        let text = src[line_start..line_end].trim_end_matches('\r');
        let gutter = line.to_string();
        let _ = writeln!(out, "{} |", " ".repeat(gutter.len()));
        let _ = writeln!(out, "{gutter} | {}", text.replace('\t', " "));
        let end = self.span.end.clamp(start, line_end.max(start));
        let width = src[floor_char(src, start)..floor_char(src, end)]
            .chars()
            .count()
            .max(1);
        let _ = writeln!(
            out,
            "{} | {}{}",
            " ".repeat(gutter.len()),
            " ".repeat(col - 1),
            "^".repeat(width)
        );
        for note in &self.notes {
            let _ = writeln!(out, "{} = {note}", " ".repeat(gutter.len()));
        }
        out
    }
}

/// Renders every diagnostic, errors and warnings in source order.
pub fn render_all(diags: &[Diagnostic], src: &str, file_name: &str) -> String {
    let mut sorted: Vec<&Diagnostic> = diags.iter().collect();
    sorted.sort_by_key(|d| d.span.start);
    sorted.iter().map(|d| d.render(src, file_name)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_line_col_and_caret() {
        let src = "FUNCTION_BLOCK a\nVAR_INPUT\n  x REAL;\n";
        let d = Diagnostic::error("expected `:` after the variable name", Span::new(31, 35));
        let text = d.render(src, "a.fcl");
        assert!(text.starts_with("a.fcl:3:5: error: expected `:`"), "{text}");
        assert!(text.contains("3 |   x REAL;"), "{text}");
        assert!(text.contains("\n  |     ^^^^\n"), "{text}");
    }

    #[test]
    fn line_col_counts_chars_not_bytes() {
        assert_eq!(line_col("μx\nab", 2), (1, 2));
        assert_eq!(line_col("μx\nab", 5), (2, 2));
    }
}
