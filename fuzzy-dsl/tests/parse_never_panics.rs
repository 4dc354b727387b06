//! Property tests: no input makes the parser (or the validator, or rendering) panic,
//! and every diagnostic points inside the text.

use proptest::prelude::*;

fn check(src: &str) {
    match fuzzy_dsl::load(src) {
        Ok((_, warnings)) => {
            for d in &warnings {
                assert!(
                    d.span.start <= d.span.end && d.span.end <= src.len(),
                    "{d:?}"
                );
            }
            let _ = fuzzy_dsl::diag::render_all(&warnings, src, "p.fcl");
        }
        Err(diags) => {
            assert!(
                diags.iter().any(fuzzy_dsl::Diagnostic::is_error),
                "Err without an error"
            );
            for d in &diags {
                assert!(
                    d.span.start <= d.span.end && d.span.end <= src.len(),
                    "{d:?} in {src:?}"
                );
            }
            let text = fuzzy_dsl::diag::render_all(&diags, src, "p.fcl");
            assert!(text.contains("error:"));
        }
    }
}

const WORDS: &[&str] = &[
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
    "END_OPTION",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "ACCU",
    "ACT",
    "AND",
    "OR",
    "NOT",
    "IF",
    "THEN",
    "IS",
    "WITH",
    "RULE",
    "ENABLED",
    "LOCK",
    "REAL",
    "NC",
    "COG",
    "MIN",
    "MAX",
    "TRIAN",
    "Triangle",
    "GAUSS",
    "FUNCTION",
    "Function",
    "SINGLETONS",
    "Linear",
    "Discrete",
    "very",
    "any",
    "x",
    "y",
    "lo",
    "hi",
    "sin",
    ":=",
    ":",
    ";",
    "(",
    ")",
    ",",
    "..",
    "|",
    "+",
    "-",
    "*",
    "/",
    "^",
    "0",
    "1",
    "2.5",
    "-3",
    "1e3",
    "nan",
    "inf",
    "(*",
    "*)",
    "/*",
    "*/",
    "//",
    "#",
    "\n",
    " ",
];

const VALID: &str = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x TERM lo := TRIAN 0 0 10; TERM hi := Triangle 0 10 10 0.5; END_FUZZIFY
DEFUZZIFY y TERM lo := (0, 1) (10, 0); TERM hi := FUNCTION 2 * sin(x) ^ -1;
  METHOD : COG; DEFAULT := nan | NC; RANGE := (0 .. 10); END_DEFUZZIFY
RULEBLOCK r AND : MIN; ACT : MIN; ACCU : MAX;
  RULE 1 : IF NOT (x IS lo OR x IS very hi) THEN y IS lo WITH 0.5;
  RULE 2 : if x is not hi then y is hi
END_RULEBLOCK
END_FUNCTION_BLOCK
";

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_strings_never_panic(s in "\\PC{0,300}") {
        check(&s);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        let s = String::from_utf8_lossy(&bytes);
        check(&s);
    }

    #[test]
    fn fcl_token_soup_never_panics(words in proptest::collection::vec(proptest::sample::select(WORDS), 0..120)) {
        check(&words.join(" "));
    }

    #[test]
    fn damaged_valid_files_never_panic(cuts in proptest::collection::vec((0usize..VALID.len(), 0usize..6, proptest::sample::select(WORDS)), 1..6)) {
        let mut s = VALID.to_string();
        for (at, len, word) in cuts {
            let at = at.min(s.len());
            let at = (0..=at).rev().find(|i| s.is_char_boundary(*i)).unwrap_or(0);
            let end = (at + len).min(s.len());
            let end = (end..=s.len()).find(|i| s.is_char_boundary(*i)).unwrap_or(s.len());
            s.replace_range(at..end, word);
        }
        check(&s);
    }
}

#[test]
fn the_valid_seed_is_valid() {
    let (file, _) = fuzzy_dsl::load(VALID).unwrap_or_else(|d| panic!("{d:#?}"));
    assert_eq!(file.blocks[0].rule_blocks[0].rules.len(), 2);
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let open = "(".repeat(100_000);
    let src = format!(
        "FUNCTION_BLOCK t VAR_INPUT x : REAL; END_VAR RULEBLOCK r RULE 1 : IF {open} x IS a THEN y IS b; END_RULEBLOCK END_FUNCTION_BLOCK"
    );
    check(&src);
    let src = format!(
        "FUNCTION_BLOCK t DEFUZZIFY y TERM t := FUNCTION {open}1; END_DEFUZZIFY END_FUNCTION_BLOCK"
    );
    check(&src);
    let src = format!(
        "FUNCTION_BLOCK t DEFUZZIFY y TERM t := FUNCTION {}1; END_DEFUZZIFY END_FUNCTION_BLOCK",
        "-".repeat(100_000)
    );
    check(&src);
}
