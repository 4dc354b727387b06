//! The statement reader: every statement of a file read, by the direct rule
//! reader or the grammar, and handed to the assembler in file order. A statement
//! that does not parse becomes one diagnostic, and reading goes on at the next
//! statement (`recover`).

use super::assemble::Assembler;
use crate::diag::Diagnostic;
use crate::model::{Membership, Span, Term};
use crate::names::keywords;
use crate::names::suggest::best;
use crate::syntax::boundary::{chunk_end, next_char, resync, statement_limit, unknown_word};
use crate::syntax::direct;
use crate::syntax::expected::{self, Context};
use crate::syntax::grammar::{FclParser, Rule};
use crate::syntax::lower::Lower;
use crate::syntax::stmt::Stmt;
use crate::syntax::trivia::Trivia;
use pest::Parser;

/// How [`statements`] reads a file (tests check that all three build the same
/// model and report the same diagnostics).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(super) enum Pass {
    /// Plain rules read directly (`syntax/direct.rs`), other statements by the
    /// grammar one at a time; at the first sign of trouble the file is read
    /// again `Chunked`.
    Direct,
    /// Runs of statements by the grammar, chunk by chunk, broken chunks `Statementwise`.
    #[cfg_attr(not(test), allow(dead_code))]
    Chunked,
    /// One statement at a time by the grammar, with error recovery.
    Statementwise,
}

/// Every statement of a file, read and assembled.
pub(super) struct Reading<'a> {
    /// The assembler holding the statements.
    pub asm: Assembler<'a>,
    /// The syntax errors (and an unclosed comment).
    pub diags: Vec<Diagnostic>,
    /// pest's error on the whole file, when the chunks did not parse but no
    /// statement on its own failed.
    pub grammar_error: Option<pest::error::Error<Rule>>,
}

/// Reads every statement of `src` as `pass` says.
pub(super) fn statements<'a>(src: &'a str, trivia: &Trivia, pass: Pass) -> Reading<'a> {
    let mut diags: Vec<Diagnostic> = trivia.unclosed.iter().cloned().collect();
    let mut asm = Assembler::new(src);
    let mut grammar_error = None;
    if trivia.unclosed.is_none() && pass != Pass::Statementwise {
        let done = pass == Pass::Direct && {
            let mut direct_asm = Assembler::new(src);
            let ok = direct(src, trivia, &mut direct_asm);
            if ok {
                asm = direct_asm;
            }
            ok
        };
        if !done && !chunked(src, trivia, &mut asm, &mut diags) {
            grammar_error = FclParser::parse(Rule::file, src).err();
        }
    } else {
        recover(src, trivia, &mut asm, &mut diags, 0, src.len());
    }
    Reading {
        asm,
        diags,
        grammar_error,
    }
}

/// The direct pass: plain rules by `direct::rule`, every other statement (and every
/// rule it declines) by the grammar, one statement at a time, as in `recover`.
/// Returns `false`, leaving `asm` to be thrown away, at anything that could make
/// a diagnostic: a statement the grammar rejects, a misplaced declaration or a
/// misspelt keyword, a lowering error. Such files are read again by `chunked`, so
/// their diagnostics are exactly those of the grammar's passes.
fn direct(src: &str, trivia: &Trivia, asm: &mut Assembler) -> bool {
    let mut pos = trivia.skip(src, 0);
    while pos < src.len() {
        if let Some((rule, end)) = direct::rule(src, trivia, pos) {
            asm.push(Stmt::Rule(rule));
            pos = trivia.skip(src, end);
            continue;
        }
        let in_var = asm.in_var_section();
        if !in_var && unknown_word(src, pos).is_some() {
            return false;
        }
        let limit = statement_limit(src, trivia, pos, in_var);
        let Ok(mut pairs) = FclParser::parse(Rule::statement, &src[pos..limit]) else {
            return false;
        };
        let Some(p) = pairs.next() else { return false };
        let kind = p.clone().into_inner().next().map(|c| c.as_rule());
        let end = pos + p.as_span().end();
        // A rule without `;` ends where the grammar's look-ahead says; cut off at
        // `limit`, it might not end there within the whole text.
        let open_rule = kind == Some(Rule::rule_def) && !src[..end].ends_with(';');
        if (kind == Some(Rule::var_decl) && !in_var) || open_rule || end <= pos {
            return false;
        }
        let mut lower = Lower::new(pos);
        lower.walk(p, asm);
        if !lower.diags.is_empty() {
            return false;
        }
        pos = trivia.skip(src, end);
    }
    true
}

/// The fast pass: parse runs of statements, chunk by chunk, and lower them as they
/// come. A chunk that does not parse (or holds a misplaced declaration, probably a
/// misspelt keyword) goes through the statement-wise pass instead. Returns whether
/// every chunk parsed.
fn chunked(src: &str, trivia: &Trivia, asm: &mut Assembler, diags: &mut Vec<Diagnostic>) -> bool {
    // An OPTION body may hold anything, so such files are read in one piece.
    let whole = src
        .as_bytes()
        .windows(6)
        .any(|w| w.eq_ignore_ascii_case(b"OPTION"));
    let mut all_ok = true;
    let mut pos = 0;
    while pos < src.len() {
        let end = if whole {
            src.len()
        } else {
            chunk_end(src, trivia, pos)
        };
        match FclParser::parse(Rule::statements, &src[pos..end]) {
            Ok(mut pairs) => {
                let mut lower = Lower::new(pos);
                let stmts = pairs.next().map(pest::iterators::Pair::into_inner);
                let mut resumed = None;
                for st in stmts.into_iter().flatten() {
                    let is_decl = st
                        .clone()
                        .into_inner()
                        .next()
                        .is_some_and(|c| c.as_rule() == Rule::var_decl);
                    if is_decl && !asm.in_var_section() {
                        all_ok = false;
                        let at = pos + st.as_span().start();
                        diags.append(&mut lower.diags);
                        resumed = Some(recover(src, trivia, asm, diags, at, end));
                        break;
                    }
                    lower.walk(st, asm);
                }
                diags.append(&mut lower.diags);
                pos = resumed.map_or(end, |r| r.max(end));
            }
            Err(_) => {
                all_ok = false;
                pos = recover(src, trivia, asm, diags, pos, end).max(end);
            }
        }
    }
    all_ok
}

/// The statement-wise pass over `from..to`: parse, lower and assemble one
/// statement at a time; returns where it stopped (at or after `to`).
fn recover(
    src: &str,
    trivia: &Trivia,
    asm: &mut Assembler,
    diags: &mut Vec<Diagnostic>,
    from: usize,
    to: usize,
) -> usize {
    let mut pos = trivia.skip(src, from);
    while pos < to {
        // A word that is no keyword where only keywords may stand: a misspelling.
        if !asm.in_var_section() {
            if let Some(tok) = unknown_word(src, pos) {
                pos = misspelt(src, trivia, asm, diags, pos, tok);
                pos = trivia.skip(src, pos);
                continue;
            }
        }
        let limit = statement_limit(src, trivia, pos, asm.in_var_section());
        match FclParser::parse(Rule::statement, &src[pos..limit]) {
            Ok(mut pairs) => {
                let Some(p) = pairs.next() else { break };
                let end = pos + p.as_span().end();
                let mut lower = Lower::new(pos);
                lower.walk(p, asm);
                diags.append(&mut lower.diags);
                pos = end.max(next_char(src, pos));
            }
            Err(_) if asm.in_var_section() && keyword_like(src, pos, asm).is_some() => {
                let tok = unknown_word(src, pos).unwrap_or("");
                pos = misspelt(src, trivia, asm, diags, pos, tok);
            }
            Err(e) => {
                let cx = Context {
                    src,
                    trivia,
                    base: pos,
                    statements: asm.expected_here(),
                };
                let d = expected::diagnose(&e, &cx);
                let err_pos = d.span.start.max(pos);
                diags.push(d);
                let next =
                    resync(src, trivia, err_pos, asm.in_var_section()).max(next_char(src, pos));
                placeholder(src, pos, next, asm);
                pos = next;
            }
        }
        pos = trivia.skip(src, pos);
    }
    pos
}

/// The statement keyword the word at `pos` most likely misspells.
fn keyword_like(src: &str, pos: usize, asm: &Assembler) -> Option<&'static str> {
    let tok = unknown_word(src, pos)?;
    let mut candidates: Vec<&'static str> = asm
        .expected_here()
        .iter()
        .copied()
        .filter(|k| !k.contains(' '))
        .collect();
    candidates.extend(keywords::statement_suggestions());
    best(tok, &candidates)
}

/// Reports a misspelt keyword, then parses the statement as if it were spelt
/// right (so that what it defines still exists); returns where to go on.
fn misspelt(
    src: &str,
    trivia: &Trivia,
    asm: &mut Assembler,
    diags: &mut Vec<Diagnostic>,
    pos: usize,
    tok: &str,
) -> usize {
    let span = Span::new(pos, pos + tok.len());
    let Some(kw) = keyword_like(src, pos, asm) else {
        let expected = asm.expected_here();
        let list = match expected {
            [one] => one.to_string(),
            [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
            [] => "a statement".to_string(),
        };
        diags.push(Diagnostic::error(
            format!("expected {list}, found `{tok}`"),
            span,
        ));
        return resync(src, trivia, pos, asm.in_var_section()).max(next_char(src, pos));
    };
    diags.push(Diagnostic::error(
        format!("unknown keyword `{tok}`; did you mean {kw}?"),
        span,
    ));
    let width = kw.len().max(tok.len());
    let Some(base) = (pos + tok.len()).checked_sub(width) else {
        return resync(src, trivia, pos, asm.in_var_section()).max(next_char(src, pos));
    };
    let limit = statement_limit(src, trivia, pos, asm.in_var_section());
    let fixed = format!("{kw:<width$}{}", &src[pos + tok.len()..limit]);
    match FclParser::parse(Rule::statement, &fixed) {
        Ok(mut pairs) => {
            let Some(p) = pairs.next() else {
                return src.len();
            };
            let end = base + p.as_span().end();
            let mut lower = Lower::new(base);
            lower.walk(p, asm);
            diags.append(&mut lower.diags);
            end.max(pos + tok.len())
        }
        Err(_) => resync(src, trivia, pos, asm.in_var_section()).max(next_char(src, pos)),
    }
}

/// Keeps the name a failed statement would have defined, so that its uses do not
/// raise "undefined" errors as well.
fn placeholder(src: &str, start: usize, end: usize, asm: &mut Assembler) {
    let text = &src[start..end.min(src.len())];
    let mut words = text.split(|c: char| !(c.is_alphanumeric() || c == '_'));
    let Some(first) = words.next() else { return };
    let span = Span::new(start, start + text.trim_end().len());
    if first.eq_ignore_ascii_case("TERM") {
        let Some(name) = words.find(|w| !w.is_empty()) else {
            return;
        };
        if asm.in_term_section() {
            asm.push(Stmt::Term {
                term: Term {
                    name: name.to_string(),
                    span,
                    mf: Membership::Points(Vec::new()),
                    height: 1.0,
                },
                poisoned: true,
            });
        }
    } else if asm.in_var_section() && first.starts_with(|c: char| c.is_alphabetic() || c == '_') {
        asm.poisoned.push(span);
        asm.push(Stmt::VarDecl {
            names: vec![(first.to_string(), Span::new(start, start + first.len()))],
            ty: "REAL".to_string(),
            span,
        });
    }
}
