//! A line writer that prints each line's comments with it.

use super::comments::{is_line_comment, Anchor, Placement, Slot};

/// How comment texts are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CommentStyle {
    /// As written in the source.
    Verbatim,
    /// As `//` line comments (fuzzylite rejects `(* *)`).
    SlashSlash,
}

/// Builds the output text line by line.
pub(crate) struct Writer {
    out: String,
    placement: Placement,
    style: CommentStyle,
    indent: &'static str,
}

impl Writer {
    /// A writer that takes its comments from `placement`.
    pub(crate) fn new(placement: Placement, style: CommentStyle, indent: &'static str) -> Writer {
        Writer {
            out: String::new(),
            placement,
            style,
            indent,
        }
    }

    /// An empty line, unless the output is empty or already ends with one.
    pub(crate) fn blank(&mut self) {
        if !self.out.is_empty() && !self.out.ends_with("\n\n") {
            self.out.push('\n');
        }
    }

    /// Prints `text` at `level`, preceded by the anchor's leading comments and
    /// followed by its trailing ones.
    pub(crate) fn line(&mut self, level: usize, text: &str, anchor: Option<Anchor>) {
        if let Some(anchor) = anchor {
            let leading = self.placement.take(anchor, Slot::Leading);
            self.own_lines(level, &leading);
        }
        let trailing = anchor.map_or_else(Vec::new, |a| self.placement.take(a, Slot::Trailing));
        self.text_line(level, text, &trailing);
    }

    /// Prints the `END_…` line of `anchor`, preceded by its footer comments at
    /// `footer_level`.
    pub(crate) fn close(&mut self, level: usize, footer_level: usize, text: &str, anchor: Anchor) {
        let footer = self.placement.take(anchor, Slot::Footer);
        self.own_lines(footer_level, &footer);
        let trailing = self.placement.take(anchor, Slot::EndTrailing);
        self.text_line(level, text, &trailing);
    }

    /// The finished text, with any comment whose item was not printed at the end.
    pub(crate) fn finish(mut self) -> String {
        let rest = self.placement.take_rest();
        if !rest.is_empty() {
            self.blank();
            self.own_lines(0, &rest);
        }
        self.out
    }

    fn pad(&mut self, level: usize) {
        for _ in 0..level {
            self.out.push_str(self.indent);
        }
    }

    fn text_line(&mut self, level: usize, text: &str, trailing: &[String]) {
        self.pad(level);
        self.out.push_str(text);
        for comment in trailing {
            self.out.push(' ');
            match self.style {
                CommentStyle::Verbatim => self.out.push_str(comment),
                CommentStyle::SlashSlash => {
                    let body = comment_body(comment)
                        .split_whitespace()
                        .collect::<Vec<_>>()
                        .join(" ");
                    self.out.push_str("//");
                    if !body.is_empty() {
                        self.out.push(' ');
                        self.out.push_str(&body);
                    }
                }
            }
        }
        self.out.push('\n');
    }

    fn own_lines(&mut self, level: usize, comments: &[String]) {
        for comment in comments {
            match self.style {
                CommentStyle::Verbatim => {
                    self.pad(level);
                    self.out.push_str(comment);
                    self.out.push('\n');
                }
                CommentStyle::SlashSlash => {
                    let body = comment_body(comment);
                    let lines: Vec<&str> = body.lines().map(str::trim).collect();
                    // Drop the blank first and last lines of a boxed block comment.
                    let start = lines
                        .iter()
                        .position(|l| !l.is_empty())
                        .unwrap_or(lines.len());
                    let end = lines
                        .iter()
                        .rposition(|l| !l.is_empty())
                        .map_or(start, |e| e + 1);
                    if start == end {
                        self.pad(level);
                        self.out.push_str("//\n");
                    }
                    for line in &lines[start..end] {
                        self.pad(level);
                        self.out.push_str("//");
                        if !line.is_empty() {
                            self.out.push(' ');
                            self.out.push_str(line);
                        }
                        self.out.push('\n');
                    }
                }
            }
        }
    }
}

/// The text of a comment without its delimiters.
fn comment_body(comment: &str) -> &str {
    if is_line_comment(comment) {
        let body = comment.strip_prefix("//").unwrap_or(comment);
        body.strip_prefix('#').unwrap_or(body).trim()
    } else if let Some(inner) = comment.strip_prefix("(*") {
        inner.strip_suffix("*)").unwrap_or(inner)
    } else if let Some(inner) = comment.strip_prefix("/*") {
        inner.strip_suffix("*/").unwrap_or(inner)
    } else {
        comment
    }
}
