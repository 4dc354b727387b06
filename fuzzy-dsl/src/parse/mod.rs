//! FCL text → [`crate::model`]: the pest grammar in `fcl.pest` and the lowering.
//!
//! A file is parsed whole first. When that fails, it is parsed again one statement
//! at a time: each failing statement yields one diagnostic, the parser skips to the
//! next line that starts a statement, and goes on, so that a file's syntax errors
//! come out together. Either way the statements are lowered ([`lower`]) and put
//! together into blocks ([`assemble`]), which also reports a missing `END_*` or a
//! statement in the wrong block in words.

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

    let whole = if trivia.unclosed.is_none() && !statementwise {
        Some(FclParser::parse(Rule::file, src))
    } else {
        None
    };
    let mut fast_error = None;
    match whole {
        Some(Ok(mut pairs)) => {
            let mut lower = Lower::new(0);
            if let Some(p) = pairs.next() {
                lower.walk(p, &mut asm);
            }
            diags.append(&mut lower.diags);
        }
        Some(Err(e)) => {
            fast_error = Some(e);
            recover(src, &trivia, &mut asm, &mut diags);
        }
        None => recover(src, &trivia, &mut asm, &mut diags),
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

/// The statement-wise pass: parse, lower and assemble one statement at a time.
fn recover(src: &str, trivia: &Trivia, asm: &mut Assembler, diags: &mut Vec<Diagnostic>) {
    let mut pos = trivia.skip(src, 0);
    while pos < src.len() {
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
