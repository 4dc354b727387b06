//! FCL text → [`crate::model`].
//!
//! The work runs one way, each step in its own module: the comments and blanks
//! are scanned once (`syntax::trivia`); the text is split into
//! statements (`syntax::boundary`); each statement is read (`read.rs`,
//! by the direct rule reader `syntax::direct` or by the grammar and
//! its lowering `syntax::lower`, with error recovery inside the
//! statement reader); the statements are put together into the model
//! (`assemble.rs`).
//!
//! First the direct pass: plain `RULE` statements (most of a large rule base) are
//! read by a small hand-written reader (`syntax/direct.rs`) that builds exactly what the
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
//! are lowered (`syntax/lower.rs`) and put together into blocks (`assemble.rs`), which
//! reports a missing `END_*` or a statement in the wrong block in words; the
//! `file` rule of the grammar spells out the same block structure.

mod assemble;
mod read;

use crate::diag::Diagnostic;
use crate::model::{FclFile, Span};
use crate::syntax::expected::{self, Context};
use crate::syntax::trivia;
use read::{Pass, Reading};

/// The pest parser generated from the grammar (re-exported from [`crate::syntax`]).
pub use crate::syntax::grammar;

/// Parses FCL source into the typed model. Syntax errors come back as diagnostics.
///
/// When the file has errors, the (partial) model is validated as well and the
/// result holds every error found (syntax and semantic), in source order.
pub fn parse(src: &str) -> Result<FclFile, Vec<Diagnostic>> {
    parse_with(src, Pass::Direct)
}

/// `parse`, reading the statements as `pass` says: scan the trivia, read the
/// statements into the assembler, finish the model, then (for a broken file)
/// add the semantic errors of the partial model.
fn parse_with(src: &str, pass: Pass) -> Result<FclFile, Vec<Diagnostic>> {
    let trivia = trivia::scan(src);
    let Reading {
        asm,
        mut diags,
        grammar_error,
    } = read::statements(src, &trivia, pass);

    let eof = trivia.token_end_before(src, src.len());
    let (mut file, mut structural, poisoned) =
        asm.finish(Span::new(eof, eof), trivia.unclosed.is_some());
    diags.append(&mut structural);
    if diags.is_empty() {
        if let Some(e) = grammar_error {
            // The statement-wise pass found nothing: report pest's own finding.
            let cx = Context {
                src,
                trivia: &trivia,
                base: 0,
                statements: crate::names::keywords::statements(),
            };
            diags.push(expected::diagnose(&e, &cx));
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
        assert!(
            src.len() > 6 * crate::syntax::boundary::CHUNK,
            "{} bytes",
            src.len()
        );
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
