//! FCL text → [`crate::model`]: the pest grammar in `fcl.pest` and the lowering.
//!
//! The file is read in chunks of about 16 KiB of whole statements (pest's token
//! queue for a chunk stays in cache while it is lowered). A chunk that does not
//! parse is read again one statement at a time: each failing statement yields one
//! diagnostic, the parser skips to the next line that starts a statement and goes
//! on, so that a file's syntax errors come out together. Either way the statements
//! are lowered (`lower.rs`) and put together into blocks (`assemble.rs`), which
//! reports a missing `END_*` or a statement in the wrong block in words; the
//! `file` rule of the grammar spells out the same block structure.

mod assemble;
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
    parse_with(src, false)
}

/// `parse`, optionally going statement by statement from the start (tests use
/// this to check that both passes build the same model).
fn parse_with(src: &str, statementwise: bool) -> Result<FclFile, Vec<Diagnostic>> {
    let trivia = trivia::scan(src);
    let mut diags: Vec<Diagnostic> = trivia.unclosed.iter().cloned().collect();
    let mut asm = Assembler::new(src);

    let mut fast_error = None;
    if trivia.unclosed.is_none() && !statementwise {
        if !chunked(src, &trivia, &mut asm, &mut diags) {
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
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../../shared/fcl-corpus/jfuzzylogic"),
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

    #[test]
    fn both_passes_build_the_same_model() {
        let files = sources();
        assert!(files.len() >= 18, "no example files found");
        for (name, src) in files {
            let whole = parse_with(&src, false);
            let stepwise = parse_with(&src, true);
            match (&whole, &stepwise) {
                (Ok(a), Ok(b)) => {
                    assert_eq!(a, b, "{name}");
                    // Spans compare equal by design; check them for real.
                    let sa = serde_json::to_string(a).expect("json");
                    let sb = serde_json::to_string(b).expect("json");
                    assert_eq!(sa, sb, "{name}");
                }
                (Err(a), Err(b)) => {
                    let ma: Vec<&str> = a.iter().map(|d| d.message.as_str()).collect();
                    let mb: Vec<&str> = b.iter().map(|d| d.message.as_str()).collect();
                    assert_eq!(ma, mb, "{name}");
                }
                _ => panic!("{name}: {whole:?} vs {stepwise:?}"),
            }
        }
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
        let a = parse_with(&src, false).expect("valid");
        let b = parse_with(&src, true).expect("valid");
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
        let a = parse_with(&src, false).expect_err("broken");
        let b = parse_with(&src, true).expect_err("broken");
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
}
