//! Byte spans into the source text and their line and column.

use serde::{Deserialize, Serialize};

/// A byte range `start..end` in the source text.
///
/// `PartialEq` always returns `true`, so that spans do not affect model equality.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// A span covering `start..end`.
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }
}

impl PartialEq for Span {
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}

/// 1-based line and column (in characters) of byte offset `pos` in `src`.
pub fn line_col(src: &str, pos: usize) -> (usize, usize) {
    let pos = floor_char(src, pos);
    let before = &src[..pos];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// `pos` clamped to `src` and moved back to a character boundary.
pub fn floor_char(src: &str, mut pos: usize) -> usize {
    pos = pos.min(src.len());
    while !src.is_char_boundary(pos) {
        pos -= 1;
    }
    pos
}

/// The start of every line of a text, for many line look-ups in one text.
pub struct LineStarts(Vec<usize>);

impl LineStarts {
    /// Indexes the lines of `src`.
    pub fn new(src: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(src.match_indices('\n').map(|(i, _)| i + 1));
        LineStarts(starts)
    }

    /// The 0-based line that holds byte `pos` (as `line_col(src, pos).0 - 1`).
    pub fn line_of(&self, pos: usize) -> usize {
        self.0.partition_point(|&s| s <= pos) - 1
    }

    /// The byte where 0-based `line` starts.
    pub fn start(&self, line: usize) -> usize {
        self.0[line]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_chars_not_bytes() {
        assert_eq!(line_col("μx\nab", 2), (1, 2));
        assert_eq!(line_col("μx\nab", 5), (2, 2));
    }

    #[test]
    fn line_starts_agree_with_line_col() {
        let src = "ab\n\ncd\ne";
        let lines = LineStarts::new(src);
        for pos in 0..=src.len() {
            assert_eq!(lines.line_of(pos) + 1, line_col(src, pos).0, "{pos}");
        }
        assert_eq!(lines.start(2), 4);
    }
}
