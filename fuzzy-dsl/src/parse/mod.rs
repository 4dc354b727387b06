//! FCL text → [`crate::model`]: the pest grammar in `fcl.pest` and the lowering.
//!
//! First the direct pass: plain `RULE` statements (most of a large rule base) are
//! read by a small hand-written reader (`fast.rs`) that builds exactly what the
//! grammar and the lowering would, and every other statement by the grammar, one
//! at a time. It gives up on a file at the first statement that would need a
//! diagnostic; that file is then read as follows, so that the diagnostics are the
//! grammar's. (Parsing a generated 10,000-rule file went from about 10 to over
//! 50 MiB/s: `cargo bench -p fuzzy-dsl --bench parse`.)
//!
//! Otherwise the file is read in chunks of about 16 KiB of whole statements (pest's token
//! queue for a chunk stays in cache while it is lowered). A chunk that does not
//! parse is read again one statement at a time: each failing statement yields one
//! diagnostic, the parser skips to the next line that starts a statement and goes
//! on, so that a file's syntax errors come out together. Either way the statements
//! are lowered (`lower.rs`) and put together into blocks (`assemble.rs`), which
//! reports a missing `END_*` or a statement in the wrong block in words; the
//! `file` rule of the grammar spells out the same block structure.

mod assemble;
mod fast;
pub mod grammar;
mod lower;
mod names;
mod syntax;
mod trivia;

use crate::diag::Diagnostic;
use crate::model::{FclFile, Span, Term};
use assemble::Assembler;
use grammar::{FclParser, Rule};
use lower::{Lower, Stmt};
use pest::Parser;
use trivia::Trivia;

pub(crate) use names::did_you_mean;

/// Parses FCL source into the typed model. Syntax errors come back as diagnostics.
///
/// When the file has errors, the (partial) model is validated as well and the
/// result holds every error found (syntax and semantic), in source order.
pub fn parse(src: &str) -> Result<FclFile, Vec<Diagnostic>> {
    parse_with(src, Pass::Direct)
}

/// How [`parse_with`] reads the statements (tests check that all three build
/// the same model and report the same diagnostics).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Pass {
    /// Plain rules read directly (`fast.rs`), other statements by the grammar one
    /// at a time; at the first sign of trouble the file is read again `Chunked`.
    Direct,
    /// Runs of statements by the grammar, chunk by chunk, broken chunks `Statementwise`.
    #[cfg_attr(not(test), allow(dead_code))]
    Chunked,
    /// One statement at a time by the grammar, with error recovery.
    Statementwise,
}

/// `parse`, reading the statements as `pass` says.
fn parse_with(src: &str, pass: Pass) -> Result<FclFile, Vec<Diagnostic>> {
    let trivia = trivia::scan(src);
    let mut diags: Vec<Diagnostic> = trivia.unclosed.iter().cloned().collect();
    let mut asm = Assembler::new(src);

    let mut fast_error = None;
    if trivia.unclosed.is_none() && pass != Pass::Statementwise {
        let done = pass == Pass::Direct && {
            let mut direct_asm = Assembler::new(src);
            let ok = direct(src, &trivia, &mut direct_asm);
            if ok {
                asm = direct_asm;
            }
            ok
        };
        if !done && !chunked(src, &trivia, &mut asm, &mut diags) {
            fast_error = FclParser::parse(Rule::file, src).err();
        }
    } else {
        recover(src, &trivia, &mut asm, &mut diags, 0, src.len());
    }

    let eof = trivia.token_end_before(src, src.len());
    let (mut file, mut structural, poisoned) =
        asm.finish(Span::new(eof, eof), trivia.unclosed.is_some());
    diags.append(&mut structural);
    if diags.is_empty() {
        if let Some(e) = fast_error {
            // The statement-wise pass found nothing: report pest's own finding.
            let cx = syntax::Context {
                src,
                trivia: &trivia,
                base: 0,
                statements: assemble::ALL_STATEMENTS,
            };
            diags.push(syntax::diagnose(&e, &cx));
        }
    }

    let option_spans: Vec<Span> = file
        .blocks
        .iter()
        .flat_map(|b| b.options.iter().map(|o| o.span))
        .collect();
    file.comments = trivia
        .comments
        .into_iter()
        .filter(|c| !option_spans.iter().any(|o| within(c.span, *o)))
        .collect();

    if diags.is_empty() {
        return Ok(file);
    }
    // The partial model of a broken file still shows its semantic errors, but
    // not warnings (a term looks unused when the rule using it did not parse).
    // After an unclosed comment the model is cut short: nothing more to say.
    if trivia.unclosed.is_none() {
        let semantic = crate::validate::validate(&file);
        diags.extend(
            semantic
                .into_iter()
                .filter(|d| d.is_error() && !poisoned.iter().any(|p| within(d.span, *p))),
        );
    }
    diags.sort_by_key(|d| d.span.start);
    Err(diags)
}

fn within(inner: Span, outer: Span) -> bool {
    outer.start <= inner.start && inner.end <= outer.end
}

/// The direct pass: plain rules by `fast::rule`, every other statement (and every
/// rule it declines) by the grammar, one statement at a time, as in `recover`.
/// Returns `false`, leaving `asm` to be thrown away, at anything that could make
/// a diagnostic: a statement the grammar rejects, a misplaced declaration or a
/// misspelt keyword, a lowering error. Such files are read again by `chunked`, so
/// their diagnostics are exactly those of the grammar's passes.
fn direct(src: &str, trivia: &Trivia, asm: &mut Assembler) -> bool {
    let mut pos = trivia.skip(src, 0);
    while pos < src.len() {
        if let Some((rule, end)) = fast::rule(src, trivia, pos) {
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

/// Bytes of source per pest call in the fast pass: small enough that the token
/// queue stays in cache while it is lowered, large enough to amortise the call.
const CHUNK: usize = 16 * 1024;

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
                let stmts = pairs.next().map(|p| p.into_inner());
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

/// Where the chunk starting at `pos` ends: at the first line after `pos + CHUNK`
/// that starts a statement (or the end of the file).
fn chunk_end(src: &str, trivia: &Trivia, pos: usize) -> usize {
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
                let cx = syntax::Context {
                    src,
                    trivia,
                    base: pos,
                    statements: asm.expected_here(),
                };
                let d = syntax::diagnose(&e, &cx);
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

/// The position just after the character at `pos`.
fn next_char(src: &str, pos: usize) -> usize {
    pos + src[pos..].chars().next().map_or(1, char::len_utf8)
}

/// The word at `pos` if it is an identifier but no keyword.
fn unknown_word(src: &str, pos: usize) -> Option<&str> {
    let tok = syntax::token_at(src, pos)?;
    let word = tok.starts_with(|c: char| c.is_alphabetic() || c == '_');
    let keyword = STARTERS
        .iter()
        .chain(["AND", "OR"].iter())
        .any(|k| k.eq_ignore_ascii_case(tok));
    (word && !keyword).then_some(tok)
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
    candidates.extend(STARTERS.iter().copied().filter(|k| *k != "OPTIONS"));
    names::best(tok, &candidates)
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
                    mf: crate::model::Membership::Points(Vec::new()),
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

/// Words that start a statement when they begin a line.
const STARTERS: &[&str] = &[
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "VAR",
    "END_VAR",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
    "OPTION",
    "OPTIONS",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "ACCU",
    "ACT",
    "ENABLED",
    "LOCK",
    "RULE",
];

/// Where the statement at `pos` must end at the latest: the next line that starts
/// a statement (an OPTION body may hold anything, so it runs to the end). Parsing
/// only up to there keeps the statement-wise pass linear in the file size.
fn statement_limit(src: &str, trivia: &Trivia, pos: usize, in_var: bool) -> usize {
    let first = syntax::token_at(src, pos).unwrap_or("");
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
fn resync(src: &str, trivia: &Trivia, from: usize, in_var: bool) -> usize {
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
    let Some(tok) = syntax::token_at(src, p) else {
        return false;
    };
    let rest = src[p + tok.len()..].trim_start();
    if STARTERS.iter().any(|k| k.eq_ignore_ascii_case(tok)) {
        return true;
    }
    if tok.eq_ignore_ascii_case("AND") || tok.eq_ignore_ascii_case("OR") {
        return rest.starts_with(':');
    }
    in_var
        && tok.starts_with(|c: char| c.is_alphabetic() || c == '_')
        && (rest.starts_with(':') || rest.starts_with(','))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sources() -> Vec<(String, String)> {
        let mut out = Vec::new();
        let mut dirs = vec![
            std::path::PathBuf::from("/usr/share/doc/fuzzylite/examples"),
            std::path::PathBuf::from(env!("FCL_CORPUS_RESOLVED")),
        ];
        while let Some(d) = dirs.pop() {
            let Ok(rd) = std::fs::read_dir(&d) else {
                continue;
            };
            for e in rd.flatten() {
                let p = e.path();
                if p.is_dir() {
                    dirs.push(p);
                } else if p.extension().is_some_and(|x| x == "fcl") {
                    let text = std::fs::read_to_string(&p).expect("readable");
                    out.push((p.display().to_string(), text));
                }
            }
        }
        out
    }

    /// Both results, spans included (model spans compare equal by design, so the
    /// models are compared as their `Debug` text; diagnostics by message and span).
    fn same_result(
        name: &str,
        a: &Result<FclFile, Vec<Diagnostic>>,
        b: &Result<FclFile, Vec<Diagnostic>>,
    ) {
        match (a, b) {
            (Ok(a), Ok(b)) => {
                // `Debug` shows the spans, and a NaN weight equals itself there.
                assert_eq!(format!("{a:?}"), format!("{b:?}"), "{name}");
            }
            (Err(a), Err(b)) => {
                let da: Vec<_> = a
                    .iter()
                    .map(|d| (&d.message, d.span.start, d.span.end))
                    .collect();
                let db: Vec<_> = b
                    .iter()
                    .map(|d| (&d.message, d.span.start, d.span.end))
                    .collect();
                assert_eq!(da, db, "{name}");
            }
            _ => panic!("{name}: {a:?} vs {b:?}"),
        }
    }

    /// The three passes on `src`: direct, chunked and statement-wise agree.
    fn all_passes_agree(name: &str, src: &str) {
        let direct = parse_with(src, Pass::Direct);
        let chunked = parse_with(src, Pass::Chunked);
        same_result(name, &direct, &chunked);
        let stepwise = parse_with(src, Pass::Statementwise);
        same_result(name, &chunked, &stepwise);
    }

    #[test]
    fn all_passes_build_the_same_model() {
        let files = sources();
        assert!(files.len() >= 18, "no example files found");
        for (name, src) in files {
            all_passes_agree(&name, &src);
        }
        let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/malformed");
        let mut malformed = 0;
        for e in std::fs::read_dir(&dir).expect("tests/malformed").flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "fcl") {
                let src = std::fs::read_to_string(&p).expect("readable");
                all_passes_agree(&p.display().to_string(), &src);
                malformed += 1;
            }
        }
        assert!(malformed >= 40, "{malformed} malformed files");
    }

    /// A file several chunks long, with comments, multi-line rules and blocks that
    /// straddle chunk boundaries.
    fn big_file(rules: usize, broken: &[usize]) -> String {
        let mut s = String::from(
            "FUNCTION_BLOCK big\nVAR_INPUT x : REAL; z : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n\
             FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY\n\
             FUZZIFY z TERM lo := TRIAN 0 0 1; TERM hi := TRIAN 0 1 1; END_FUZZIFY\n\
             DEFUZZIFY y TERM lo := 0; TERM hi := 1; METHOD : COGS; END_DEFUZZIFY\n",
        );
        for b in 0..3 {
            s.push_str(&format!("RULEBLOCK b{b}\n  AND : MIN;\n"));
            for i in 1..=rules {
                if i % 7 == 0 {
                    s.push_str("  (* a comment\n     over lines\n     RULE 0 : IF x IS lo THEN y IS hi; *)\n");
                }
                if broken.contains(&(b * rules + i)) {
                    s.push_str(&format!("  RULE {i} : IF x IS lo AND THEN y IS hi;\n"));
                } else if i % 5 == 0 {
                    s.push_str(&format!(
                        "  RULE {i} : IF x IS lo\n      AND NOT (z IS hi OR x IS hi)\n      THEN y IS hi WITH 0.5;\n"
                    ));
                } else {
                    s.push_str(&format!(
                        "  RULE {i} : if x is hi or z is lo then y is lo // fuzzylite style\n"
                    ));
                }
            }
            s.push_str("END_RULEBLOCK\n");
        }
        s.push_str("END_FUNCTION_BLOCK\n");
        s
    }

    #[test]
    fn chunks_build_the_same_model_as_statements() {
        let src = big_file(800, &[]);
        assert!(src.len() > 6 * CHUNK, "{} bytes", src.len());
        all_passes_agree("big_file", &src);
        let a = parse_with(&src, Pass::Chunked).expect("valid");
        let b = parse_with(&src, Pass::Statementwise).expect("valid");
        assert_eq!(
            serde_json::to_string(&a).expect("json"),
            serde_json::to_string(&b).expect("json")
        );
        assert_eq!(
            a.blocks[0]
                .rule_blocks
                .iter()
                .map(|r| r.rules.len())
                .sum::<usize>(),
            2400
        );
        assert_eq!(a.comments.len(), 3 * (800 / 7) + 3 * (800 - 800 / 5));

        let broken = [3, 700, 1300, 2399];
        let src = big_file(800, &broken);
        all_passes_agree("big_file broken", &src);
        let a = parse_with(&src, Pass::Chunked).expect_err("broken");
        let b = parse_with(&src, Pass::Statementwise).expect_err("broken");
        assert_eq!(a, b);
        assert_eq!(a.len(), broken.len(), "{a:#?}");
        assert!(
            a.iter()
                .all(|d| d.message == "expected a variable name after AND, found THEN"),
            "{a:#?}"
        );
    }

    #[test]
    fn numbers_keywords_and_comments() {
        let src = "function_block t (* a *) var_input x : real; END_VAR
            # fuzzylite comment
            fuzzify x term lo := (0, 1) (.5, 0.5) (1e1, -0); term s := -inf; END_FUZZIFY
            END_FUNCTION_BLOCK";
        let f = parse(src).expect("parses");
        let v = &f.blocks[0].variables[0];
        assert_eq!(v.ty, "REAL");
        assert_eq!(
            v.terms[0].mf,
            crate::model::Membership::Points(vec![(0.0, 1.0), (0.5, 0.5), (10.0, 0.0)])
        );
        assert_eq!(
            v.terms[1].mf,
            crate::model::Membership::Singleton(f64::NEG_INFINITY)
        );
        let texts: Vec<&str> = f.comments.iter().map(|c| c.text.as_str()).collect();
        assert_eq!(texts, ["(* a *)", "# fuzzylite comment"]);
    }

    mod differential {
        //! Random rule text, mostly well-formed, with odd spellings, blanks,
        //! comments, undefined names and bad weights: the direct pass (which reads
        //! plain rules itself) must give what the grammar's passes give.

        use super::*;
        use proptest::prelude::*;
        use proptest::sample::select;

        const HEAD: &str = "FUNCTION_BLOCK p
VAR_INPUT x : REAL; z : REAL; END_VAR
VAR_OUTPUT y : REAL; w : REAL; END_VAR
FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY
FUZZIFY z TERM lo := TRIAN 0 0 1; TERM hi := TRIAN 0 1 1; END_FUZZIFY
DEFUZZIFY y TERM lo := 0; TERM hi := 1; METHOD : COGS; END_DEFUZZIFY
DEFUZZIFY w TERM lo := 0; TERM hi := 1; METHOD : COGS; END_DEFUZZIFY
RULEBLOCK r
AND : MIN;
";

        /// Mostly one of `common`, now and then one of `odd`.
        fn pick(
            common: &'static [&'static str],
            odd: &'static [&'static str],
        ) -> impl Strategy<Value = &'static str> + Clone {
            prop_oneof![30 => select(common), 1 => select(odd)]
        }

        fn condition() -> impl Strategy<Value = String> {
            let leaf = (
                pick(&["x", "z", "y", "X"], &["q", "x\u{e9}", "NOT", "very"]),
                pick(&["IS", "is", "Is"], &["ISNT", "IS IS"]),
                pick(
                    &[
                        "",
                        "",
                        "",
                        "NOT ",
                        "not ",
                        "very ",
                        "NOT very ",
                        "not not ",
                        "somewhat extremely ",
                        "seldom ",
                    ],
                    &["very\n", "any ", "very (", "NOT NOT "],
                ),
                pick(
                    &["lo", "hi"],
                    &["any", "mid", "very", "THEN", "lo_2", "lo\u{e9}"],
                ),
            )
                .prop_map(|(v, is, m, t)| format!("{v} {is} {m}{t}"));
            leaf.prop_recursive(4, 24, 3, |inner| {
                prop_oneof![
                    4 => (inner.clone(), pick(&["AND", "OR", "and", "or", "And"], &["ANDOR", "AND AND", "THEN"]), inner.clone())
                        .prop_map(|(a, o, b)| format!("{a} {o} {b}")),
                    1 => inner.clone().prop_map(|a| format!("({a})")),
                    1 => inner.clone().prop_map(|a| format!("NOT ({a})")),
                    1 => inner.clone().prop_map(|a| format!("( {a} ) AND x IS lo")),
                    1 => inner.clone().prop_map(|a| format!("not {a}")),
                    1 => inner.prop_map(|a| format!("NOT({a})OR(x IS hi)")),
                ]
            })
        }

        fn conclusion() -> impl Strategy<Value = String> {
            (
                pick(&["y", "w", "Y"], &["x", "v", "any"]),
                pick(
                    &["", "", "", "very ", "somewhat "],
                    &["NOT ", "any ", "very;"],
                ),
                pick(&["lo", "hi"], &["mid", "any"]),
                pick(
                    &[
                        "",
                        "",
                        "",
                        " WITH 0.5",
                        " with 1",
                        " WITH .5",
                        " WITH 1e-1",
                        " WITH +0.3",
                        " WITH 0",
                    ],
                    &[
                        " WITH 2",
                        " WITH nan",
                        " WITH 1.",
                        " WITH 0.5x",
                        " WITH",
                        " WITH -inf",
                        " WITH 1E+0",
                    ],
                ),
            )
                .prop_map(|(v, h, t, w)| format!("{v} IS {h}{t}{w}"))
        }

        fn rule() -> impl Strategy<Value = (String, Vec<&'static str>)> {
            let blanks = prop_oneof![
                3 => Just(vec![" "]),
                1 => proptest::collection::vec(
                    select(&[" ", " ", " ", " ", "\n    ", "\t", " (* c *) ", " /* c */ ", " // c\n", " # c\n", "\u{a0}", "\r\n"][..]),
                    1..12,
                ),
            ];
            (
                pick(
                    &[
                        "RULE 1 : ",
                        "rule 2: ",
                        "RULE a.b :",
                        "Rule 7\t:\t",
                        "RULE 3:",
                    ],
                    &["RULE ", "RULE 1 ", "RULE 1 := ", "RULE :"],
                ),
                pick(&["IF ", "if ", "IF(", "iF "], &["IFF ", "WHEN "]),
                condition(),
                pick(&[" THEN ", " then ", " THEN\n "], &["THEN(", " THENy "]),
                proptest::collection::vec(conclusion(), 1..4),
                pick(&[", ", " and ", " AND ", " , "], &[" OR ", " ; "]),
                pick(&[";", "", " ;", "\n"], &[";;", ",", " ACT : MIN;"]),
                blanks,
            )
                .prop_map(|(r, i, c, t, k, sep, end, b)| {
                    (format!("{r}{i}{c}{t}{}{end}", k.join(sep)), b)
                })
        }

        /// Puts blanks and comments in place of some spaces.
        fn respace(text: &str, seps: &[&str]) -> String {
            let mut out = String::with_capacity(text.len() + 16);
            for (i, part) in text.split(' ').enumerate() {
                if i > 0 {
                    out.push_str(seps[i % seps.len()]);
                }
                out.push_str(part);
            }
            out
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(500))]

            #[test]
            fn direct_pass_agrees_with_the_grammar(
                rules in proptest::collection::vec(rule(), 1..6),
                extra in select(&["", "ACT : MIN;\n", "ACCU : MAX;\n", "ENABLED : TRUE;\n", "OR : MAX;\n", "END_RULEBLOCK\nRULEBLOCK s\n"][..]),
                tail in select(&["END_RULEBLOCK\nEND_FUNCTION_BLOCK\n", "END_RULEBLOCK\nEND_FUNCTION_BLOCK", "END_FUNCTION_BLOCK\n", ""][..]),
            ) {
                let mut body = String::new();
                for (i, (r, blanks)) in rules.iter().enumerate() {
                    body.push_str(&respace(r, blanks));
                    body.push('\n');
                    if i == 0 {
                        body.push_str(extra);
                    }
                }
                let src = format!("{HEAD}{body}{tail}");
                all_passes_agree(&src, &src);
            }
        }
    }
}
