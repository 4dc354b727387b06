//! Comments and whitespace, scanned once over the whole file.
//!
//! The grammar skips comments itself; this scan keeps them (with spans) for the
//! formatter, finds an unclosed block comment before pest trips over it, and lets
//! error recovery step over trivia exactly as the grammar does.

use crate::diag::Diagnostic;
use crate::model::{Comment, Span};

/// The comments of a source text, in order.
pub(crate) struct Trivia {
    /// Every comment, sorted by start.
    pub comments: Vec<Comment>,
    /// An unclosed `(*` or `/*`: the error, and the comment then runs to the end.
    pub unclosed: Option<Diagnostic>,
}

/// Scans `src` for `(* *)`, `/* */`, `//` and `#` comments.
pub(crate) fn scan(src: &str) -> Trivia {
    let bytes = src.as_bytes();
    let mut comments = Vec::new();
    let mut unclosed = None;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        let next = bytes.get(i + 1).copied();
        let end = match (b, next) {
            (b'(', Some(b'*')) | (b'/', Some(b'*')) => {
                let close = if b == b'(' { "*)" } else { "*/" };
                match src[i + 2..].find(close) {
                    Some(k) => i + 2 + k + 2,
                    None => {
                        let open = if b == b'(' { "(*" } else { "/*" };
                        unclosed = Some(Diagnostic::error(
                            format!("unclosed comment: `{open}` is never closed"),
                            Span::new(i, i + 2),
                        ));
                        bytes.len()
                    }
                }
            }
            (b'/', Some(b'/')) | (b'#', _) => src[i..].find('\n').map_or(bytes.len(), |k| i + k),
            _ => {
                i += 1;
                continue;
            }
        };
        comments.push(Comment {
            text: src[i..end].trim_end_matches('\r').to_string(),
            span: Span::new(i, end),
        });
        i = end;
    }
    Trivia { comments, unclosed }
}

impl Trivia {
    /// The first position at or after `pos` that is neither whitespace nor comment.
    pub fn skip(&self, src: &str, mut pos: usize) -> usize {
        loop {
            while let Some(c) = src.get(pos..).and_then(|r| r.chars().next()) {
                if !(c.is_whitespace() || c == '\u{FEFF}') {
                    break;
                }
                pos += c.len_utf8();
            }
            match self.comment_at(pos) {
                Some(c) => pos = c.span.end.max(pos + 1),
                None => return pos.min(src.len()),
            }
        }
    }

    /// The end of the last token before `pos` (skipping whitespace and comments backwards).
    pub fn token_end_before(&self, src: &str, mut pos: usize) -> usize {
        pos = pos.min(src.len());
        while !src.is_char_boundary(pos) {
            pos -= 1;
        }
        loop {
            while let Some(c) = src[..pos].chars().next_back() {
                if !(c.is_whitespace() || c == '\u{FEFF}') {
                    break;
                }
                pos -= c.len_utf8();
            }
            match self.comment_ending_at(pos) {
                Some(c) if c.span.start < pos => pos = c.span.start,
                _ => return pos,
            }
        }
    }

    /// The comment that starts at `pos`.
    pub fn comment_at(&self, pos: usize) -> Option<&Comment> {
        self.comments
            .binary_search_by_key(&pos, |c| c.span.start)
            .ok()
            .map(|i| &self.comments[i])
    }

    /// The comment whose span contains `pos - 1` (a comment that ends at `pos`, or
    /// a line comment whose trailing newline was already skipped).
    fn comment_ending_at(&self, pos: usize) -> Option<&Comment> {
        if pos == 0 {
            return None;
        }
        let i = self.comments.partition_point(|c| c.span.start < pos);
        let c = self.comments.get(i.checked_sub(1)?)?;
        (c.span.end >= pos).then_some(c)
    }

    /// Whether `pos` lies inside a comment.
    pub fn in_comment(&self, pos: usize) -> bool {
        let i = self.comments.partition_point(|c| c.span.start <= pos);
        i > 0 && self.comments[i - 1].span.end > pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_all_comment_styles() {
        let src = "a (* x *) b /* y */ c // z\nd # w\n";
        let t = scan(src);
        let texts: Vec<&str> = t.comments.iter().map(|c| c.text.as_str()).collect();
        assert_eq!(texts, ["(* x *)", "/* y */", "// z", "# w"]);
        assert!(t.unclosed.is_none());
        assert_eq!(t.skip(src, 1), 10);
        assert_eq!(t.token_end_before(src, 10), 1);
    }

    #[test]
    fn reports_unclosed_comment() {
        let t = scan("x\n  (* open");
        let d = t.unclosed.unwrap();
        assert_eq!(d.span.start, 4);
        assert_eq!(d.message, "unclosed comment: `(*` is never closed");
    }
}
