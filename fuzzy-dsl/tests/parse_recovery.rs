//! Error recovery: a file with many broken statements reports each of them once,
//! at the right line, and nothing else.

fn numbered_rules(n: usize, broken: impl Fn(usize) -> bool) -> (String, Vec<usize>) {
    let mut s = String::from(
        "FUNCTION_BLOCK r\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n\
         FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY\n\
         DEFUZZIFY y TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); METHOD : COG;\n\
         DEFAULT := 0; RANGE := (0 .. 1); END_DEFUZZIFY\nRULEBLOCK b\n",
    );
    let mut lines = Vec::new();
    for i in 1..=n {
        let line = s.lines().count() + 1;
        if broken(i) {
            // THEN left out: a syntax error in the middle of the rule.
            s.push_str(&format!("  RULE {i} : IF x IS lo y IS hi;\n"));
            lines.push(line);
        } else {
            s.push_str(&format!(
                "  RULE {i} : IF x IS lo OR x IS hi THEN y IS hi;\n"
            ));
        }
    }
    s.push_str("END_RULEBLOCK\nEND_FUNCTION_BLOCK\n");
    (s, lines)
}

#[test]
fn every_broken_rule_is_reported_once() {
    let (src, lines) = numbered_rules(300, |i| i % 10 == 3);
    let diags = fuzzy_dsl::load(&src).expect_err("broken rules");
    let got: Vec<(usize, usize, String)> = diags
        .iter()
        .map(|d| {
            let (l, c) = d.line_col(&src);
            (l, c, d.message.clone())
        })
        .collect();
    let want: Vec<(usize, usize, String)> = lines
        .iter()
        .map(|&l| {
            (
                l,
                23 + digits(&src, l),
                "expected AND, OR or THEN before `y`".to_string(),
            )
        })
        .collect();
    assert_eq!(got, want);
}

/// Rule numbers have 1–3 digits, which shifts the column of `y`.
fn digits(src: &str, line: usize) -> usize {
    let text = src.lines().nth(line - 1).unwrap_or("");
    text.split_whitespace().nth(1).map_or(0, str::len) - 1
}

#[test]
fn errors_in_different_blocks_all_come_out() {
    let src = "FUNCTION_BLOCK t
VAR_INPUT
    x : REAL;
    y REAL;
END_VAR
VAR_OUTPUT z : REAL; END_VAR
FUZZIFY x
    TERM a := TRIAN 0 1;
    TERM b := (0, 0) (1 1);
END_FUZZIFY
FUZZIFY y TERM c := 1; END_FUZZIFY
DEFUZZIFY z
    TERM d := 1;
    METHOD : COGX;
END_DEFUZZIFY
RULEBLOCK r
    RULE 1 : IF x IS a AND y IS c THEN z IS d;
    RULE 2 : IF x IS b THEN z IS e;
    RULE 3 : IF x IS THEN z IS d;
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let diags = fuzzy_dsl::load(src).expect_err("errors");
    let got: Vec<String> = diags
        .iter()
        .map(|d| {
            let (l, c) = d.line_col(src);
            format!("{l}:{c}: {}", d.message)
        })
        .collect();
    assert_eq!(
        got,
        [
            "4:7: expected `:` after `y`, found `REAL`",
            "8:15: `TRIAN` takes 3 parameters (a b c), found 2",
            "9:25: expected `,` after `1`, found `1`",
            "14:14: unknown defuzzification method `COGX`; did you mean `COG` or `COGS`?",
            "18:34: undefined term `e` of `z`",
            "19:22: expected a term name after IS, found `THEN`",
        ]
    );
}
