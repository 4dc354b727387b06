//! Where statements begin and end, found without the grammar: the split of a
//! file into statements that the statement readers work on, and the place to go
//! on after a statement that does not parse.

use super::tokens::token_at;
use super::trivia::Trivia;
use crate::names::keywords;

/// Bytes of source per pest call in the fast pass: small enough that the token
/// queue stays in cache while it is lowered, large enough to amortise the call.
pub(crate) const CHUNK: usize = 16 * 1024;

/// Where the chunk starting at `pos` ends: at the first line after `pos + CHUNK`
/// that starts a statement (or the end of the file).
pub(crate) fn chunk_end(src: &str, trivia: &Trivia, pos: usize) -> usize {
    let mut at = (pos + CHUNK).min(src.len());
    while !src.is_char_boundary(at) {
        at += 1;
    }
    let line_end = src[at..].find('\n').map_or(src.len(), |i| at + i);
    if line_end >= src.len() {
        return src.len();
    }
    resync(src, trivia, line_end, false)
}

/// Where the statement at `pos` must end at the latest: the next line that starts
/// a statement (an OPTION body may hold anything, so it runs to the end). Parsing
/// only up to there keeps the statement-wise pass linear in the file size.
pub(crate) fn statement_limit(src: &str, trivia: &Trivia, pos: usize, in_var: bool) -> usize {
    let first = token_at(src, pos).unwrap_or("");
    if first.eq_ignore_ascii_case("OPTION") || first.eq_ignore_ascii_case("OPTIONS") {
        return src.len();
    }
    let line_end = src[pos..].find('\n').map_or(src.len(), |i| pos + i);
    if line_end >= src.len() {
        return src.len();
    }
    let next = resync(src, trivia, line_end, in_var);
    // `resync` lands on a token; the statement may use the whitespace before it.
    next.max(line_end)
}

/// Where to try the next statement after an error at `from`: after a `;` later on
/// the same line, else the first later line that starts with a statement.
pub(crate) fn resync(src: &str, trivia: &Trivia, from: usize, in_var: bool) -> usize {
    let line_end = src[from..].find('\n').map_or(src.len(), |i| from + i);
    let mut i = from;
    while let Some(k) = src[i..line_end].find(';') {
        let after = i + k + 1;
        if !trivia.in_comment(i + k) {
            let p = trivia.skip(src, after);
            if starts_statement(src, p, in_var) {
                return p;
            }
        }
        i = after;
    }
    let mut line_start = line_end + 1;
    while line_start < src.len() {
        let mut p = line_start;
        if trivia.in_comment(p) {
            let i = trivia.comments.partition_point(|c| c.span.start <= p);
            p = trivia.comments[i - 1].span.end;
        }
        let p = trivia.skip(src, p);
        if p >= src.len() {
            return src.len();
        }
        if starts_statement(src, p, in_var) {
            return p;
        }
        line_start = src[p..].find('\n').map_or(src.len(), |i| p + i + 1);
    }
    src.len()
}

fn starts_statement(src: &str, p: usize, in_var: bool) -> bool {
    let Some(tok) = token_at(src, p) else {
        return false;
    };
    let rest = src[p + tok.len()..].trim_start();
    if keywords::starts_statement(tok) {
        return true;
    }
    if tok.eq_ignore_ascii_case("AND") || tok.eq_ignore_ascii_case("OR") {
        return rest.starts_with(':');
    }
    in_var
        && tok.starts_with(|c: char| c.is_alphabetic() || c == '_')
        && (rest.starts_with(':') || rest.starts_with(','))
}

/// The word at `pos` if it is an identifier but no keyword.
pub(crate) fn unknown_word(src: &str, pos: usize) -> Option<&str> {
    let tok = token_at(src, pos)?;
    let word = tok.starts_with(|c: char| c.is_alphabetic() || c == '_');
    (word && !keywords::is_statement_word(tok)).then_some(tok)
}

/// The position just after the character at `pos`.
pub(crate) fn next_char(src: &str, pos: usize) -> usize {
    pos + src[pos..].chars().next().map_or(1, char::len_utf8)
}
