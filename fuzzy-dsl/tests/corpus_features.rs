//! The feature table of `tests/corpus/README.md` is true: every file it lists
//! for a feature shows that feature (recognised here from the text and the
//! parsed model), every feature has a file, and the table names exactly the
//! features this test can recognise. So the corpus cannot lose a feature, and the
//! table cannot claim one, without a test failing.

mod own_corpus;

use fuzzy_dsl::model::*;
use std::collections::{BTreeMap, BTreeSet};

/// Every feature the table lists, in its order.
const FEATURES: &[&str] = &[
    "keywords-any-case",
    "comment-iec",
    "comment-block",
    "comment-line",
    "crlf",
    "bom",
    "no-final-newline",
    "tight-punctuation",
    "tight-points",
    "negative-numbers",
    "long-decimals",
    "several-function-blocks",
    "outputs-declared-first",
    "range-after-declaration",
    "range-after-terms",
    "inputs-only",
    "output-without-terms",
    "no-rules",
    "several-rule-blocks",
    "unnamed-rule-block",
    "settings-before-terms",
    "no-method",
    "trian",
    "trape",
    "gauss",
    "gauss2",
    "gbell",
    "sigm",
    "dsigm",
    "cosine",
    "singleton",
    "singletons",
    "points",
    "function",
    "function-call",
    "degenerate-triangle",
    "shoulder-triangle",
    "mixed-shapes",
    "rule-and",
    "rule-or",
    "parentheses",
    "nested-parentheses",
    "not-parenthesised",
    "not-bare",
    "is-not",
    "with-weight",
    "several-conclusions",
    "rule-without-number",
    "rule-number-leading-zero",
    "multi-line-rule",
    "accu-in-ruleblock",
    "no-act",
    "act-min",
    "act-prod",
    "and-min",
    "and-prod",
    "and-bdif",
    "and-dmin",
    "and-nipmin",
    "and-hamacher",
    "method-cog",
    "method-cogs",
    "method-cogf",
    "default-value",
    "default-nc",
    "takagi-sugeno",
    "sugeno-singletons",
    "gaussian-output-without-range",
];

const KEYWORDS: &[&str] = &[
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "END_VAR",
    "REAL",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "ACCU",
    "ACT",
    "RULE",
    "IF",
    "THEN",
    "IS",
    "AND",
    "OR",
    "NOT",
    "WITH",
];

/// `src` with every comment blanked out (same length, so spans still fit).
fn code_only(src: &str, file: &FclFile) -> String {
    let mut bytes = src.as_bytes().to_vec();
    for c in &file.comments {
        for b in &mut bytes[c.span.start..c.span.end] {
            if *b != b'\n' {
                *b = b' ';
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// The words (identifiers and numbers) of `code` with their byte offsets.
fn words(code: &str) -> Vec<(usize, &str)> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_' || c == '.';
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in code.char_indices() {
        match (is_word(c), start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push((s, &code[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, &code[s..]));
    }
    out
}

fn lexical(src: &str, code: &str, file: &FclFile, seen: &mut BTreeSet<&'static str>) {
    let mut add = |on: bool, f: &'static str| {
        if on {
            seen.insert(f);
        }
    };
    let ws = words(code);
    add(
        ws.iter()
            .any(|(_, w)| KEYWORDS.iter().any(|k| k.eq_ignore_ascii_case(w) && k != w)),
        "keywords-any-case",
    );
    for (prefix, f) in [
        ("(*", "comment-iec"),
        ("/*", "comment-block"),
        ("//", "comment-line"),
    ] {
        add(file.comments.iter().any(|c| c.text.starts_with(prefix)), f);
    }
    add(src.contains("\r\n"), "crlf");
    add(src.starts_with('\u{FEFF}'), "bom");
    add(!src.ends_with('\n'), "no-final-newline");
    let b = code.as_bytes();
    let word_char = |i: usize| b[i].is_ascii_alphanumeric() || b[i] == b'_';
    add(
        (1..b.len()).any(|i| b[i] == b':' && word_char(i - 1)),
        "tight-punctuation",
    );
    add(code.contains(")("), "tight-points");
    add(
        (1..b.len().saturating_sub(1)).any(|i| {
            // A `-` (ASCII, so a char boundary) before a digit, not after an operand.
            b[i] == b'-'
                && b[i + 1].is_ascii_digit()
                && !code[..i]
                    .trim_end()
                    .ends_with(|c: char| c.is_alphanumeric() || c == ')' || c == '_')
        }),
        "negative-numbers",
    );
    add(
        ws.iter().any(|(_, w)| {
            w.split_once('.').is_some_and(|(_, frac)| {
                frac.len() >= 12 && frac.bytes().all(|c| c.is_ascii_digit())
            })
        }),
        "long-decimals",
    );
}

fn structure(code: &str, file: &FclFile, seen: &mut BTreeSet<&'static str>) {
    let mut add = |on: bool, f: &'static str| {
        if on {
            seen.insert(f);
        }
    };
    add(file.blocks.len() > 1, "several-function-blocks");
    for fb in &file.blocks {
        let (inputs, outputs) = (fb.inputs().count(), fb.outputs().count());
        add(
            fb.variables
                .first()
                .is_some_and(|v| v.kind == VarKind::Output)
                && inputs > 0,
            "outputs-declared-first",
        );
        add(inputs > 0 && outputs == 0, "inputs-only");
        add(fb.rule_blocks.is_empty(), "no-rules");
        add(fb.rule_blocks.len() > 1, "several-rule-blocks");
        add(
            fb.rule_blocks.iter().any(|rb| rb.name.is_empty()),
            "unnamed-rule-block",
        );
        for v in &fb.variables {
            if let Some(r) = v.range_span {
                let in_block = v
                    .block_span
                    .is_some_and(|b| b.start <= r.start && r.end <= b.end);
                add(
                    !in_block && r.start > v.span.start,
                    "range-after-declaration",
                );
                add(
                    in_block && v.terms.first().is_some_and(|t| t.span.start < r.start),
                    "range-after-terms",
                );
            }
            if v.kind != VarKind::Output {
                continue;
            }
            add(v.terms.is_empty(), "output-without-terms");
            if let (Some(b), Some(t)) = (v.block_span, v.terms.first()) {
                let head = words(&code[b.start..t.span.start]);
                add(
                    head.iter().any(|(_, w)| {
                        w.eq_ignore_ascii_case("METHOD") || w.eq_ignore_ascii_case("DEFAULT")
                    }),
                    "settings-before-terms",
                );
            }
            defuzzify(v, &mut add);
        }
    }
}

fn defuzzify(v: &Variable, add: &mut impl FnMut(bool, &'static str)) {
    let Some(d) = &v.defuzzify else {
        return;
    };
    let has_terms = !v.terms.is_empty();
    add(has_terms && d.method.is_none(), "no-method");
    add(d.method == Some(DefuzzMethod::Cog), "method-cog");
    add(d.method == Some(DefuzzMethod::Cogs), "method-cogs");
    add(
        d.method == Some(DefuzzMethod::WeightedAverage),
        "method-cogf",
    );
    add(
        d.default.explicit && !d.default.keep_previous,
        "default-value",
    );
    add(d.default.keep_previous, "default-nc");
    let all = |p: fn(&Membership) -> bool| has_terms && v.terms.iter().all(|t| p(&t.mf));
    add(
        all(|m| matches!(m, Membership::Function { .. })),
        "takagi-sugeno",
    );
    add(
        all(|m| matches!(m, Membership::Singleton(_))),
        "sugeno-singletons",
    );
    add(
        v.range.is_none()
            && v.terms
                .iter()
                .any(|t| matches!(t.mf, Membership::Gaussian { .. })),
        "gaussian-output-without-range",
    );
}

fn has_call(e: &FnExpr) -> bool {
    match e {
        FnExpr::Call(..) => true,
        FnExpr::Neg(x) => has_call(x),
        FnExpr::Binary(_, a, b) => has_call(a) || has_call(b),
        FnExpr::Number(_) | FnExpr::Var(_) => false,
    }
}

fn terms(file: &FclFile, seen: &mut BTreeSet<&'static str>) {
    for v in file.blocks.iter().flat_map(|fb| &fb.variables) {
        let kinds: BTreeSet<_> = v
            .terms
            .iter()
            .map(|t| format!("{:?}", std::mem::discriminant(&t.mf)))
            .collect();
        if kinds.len() >= 3 {
            seen.insert("mixed-shapes");
        }
        for t in &v.terms {
            let shape = match &t.mf {
                Membership::Triangle { a, b, c } => {
                    if a == b && b == c {
                        seen.insert("degenerate-triangle");
                    } else if a == b || b == c {
                        seen.insert("shoulder-triangle");
                    }
                    "trian"
                }
                Membership::Trapezoid { .. } => "trape",
                Membership::Gaussian { .. } => "gauss",
                Membership::GaussianProduct { .. } => "gauss2",
                Membership::Bell { .. } => "gbell",
                Membership::Sigmoid { .. } => "sigm",
                Membership::SigmoidDifference { .. } => "dsigm",
                Membership::Cosine { .. } => "cosine",
                Membership::Singleton(_) => "singleton",
                Membership::Singletons(_) => "singletons",
                Membership::Points(_) => "points",
                Membership::Function { expr, .. } => {
                    if has_call(expr) {
                        seen.insert("function-call");
                    }
                    "function"
                }
                other => panic!("not a jFuzzyLogic shape: {other:?}"),
            };
            seen.insert(shape);
        }
    }
}

fn antecedent(a: &Antecedent, seen: &mut BTreeSet<&'static str>) {
    match a {
        Antecedent::Is(p) => {
            if p.negated {
                seen.insert("is-not");
            }
        }
        Antecedent::Not(x) => antecedent(x, seen),
        Antecedent::And(x, y) | Antecedent::Or(x, y) => {
            seen.insert(if matches!(a, Antecedent::And(..)) {
                "rule-and"
            } else {
                "rule-or"
            });
            antecedent(x, seen);
            antecedent(y, seen);
        }
    }
}

/// The written forms inside one rule's text: parentheses and the two NOTs.
fn rule_text(text: &str, seen: &mut BTreeSet<&'static str>) {
    let ws = words(text);
    let mut depth = 0usize;
    for (i, c) in text.char_indices() {
        match c {
            '(' => {
                let before = ws.iter().rev().find(|(at, _)| *at < i).map(|(_, w)| *w);
                if before.is_some_and(|w| w.eq_ignore_ascii_case("NOT")) {
                    seen.insert("not-parenthesised");
                } else {
                    seen.insert("parentheses");
                    depth += 1;
                    if depth >= 2 {
                        seen.insert("nested-parentheses");
                    }
                }
            }
            ')' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    for (k, (at, w)) in ws.iter().enumerate() {
        let after_is = k > 0 && ws[k - 1].1.eq_ignore_ascii_case("IS");
        if w.eq_ignore_ascii_case("NOT")
            && !after_is
            && !text[at + 3..].trim_start().starts_with('(')
        {
            seen.insert("not-bare");
        }
    }
    if text.contains('\n') {
        seen.insert("multi-line-rule");
    }
}

fn rules(code: &str, file: &FclFile, seen: &mut BTreeSet<&'static str>) {
    for rb in file.blocks.iter().flat_map(|fb| &fb.rule_blocks) {
        if rb.accu.is_some() {
            seen.insert("accu-in-ruleblock");
        }
        match rb.act {
            None if !rb.rules.is_empty() => {
                seen.insert("no-act");
            }
            Some(Activation::Min) => {
                seen.insert("act-min");
            }
            Some(Activation::Prod) => {
                seen.insert("act-prod");
            }
            _ => {}
        }
        if let Some(and) = rb.and {
            seen.insert(match and {
                TNorm::Min => "and-min",
                TNorm::Prod => "and-prod",
                TNorm::BoundedDifference => "and-bdif",
                TNorm::DrasticProduct => "and-dmin",
                TNorm::NilpotentMinimum => "and-nipmin",
                TNorm::HamacherProduct => "and-hamacher",
                other => panic!("not used by the corpus: {other:?}"),
            });
        }
        for r in &rb.rules {
            antecedent(&r.antecedent, seen);
            rule_text(&code[r.span.start..r.span.end], seen);
            if r.weight.is_some() || r.conclusions.iter().any(|c| c.weight.is_some()) {
                seen.insert("with-weight");
            }
            if r.conclusions.len() > 1 {
                seen.insert("several-conclusions");
            }
            match &r.label {
                None => {
                    seen.insert("rule-without-number");
                }
                Some(l) if l.len() > 1 && l.starts_with('0') => {
                    seen.insert("rule-number-leading-zero");
                }
                Some(_) => {}
            }
        }
    }
}

/// The features of one accepted corpus file.
fn features(src: &str) -> BTreeSet<&'static str> {
    let (file, _) = fuzzy_dsl::load(src).expect("an accepted file");
    let code = code_only(src, &file);
    let mut seen = BTreeSet::new();
    lexical(src, &code, &file, &mut seen);
    structure(&code, &file, &mut seen);
    terms(&file, &mut seen);
    rules(&code, &file, &mut seen);
    seen
}

/// The feature table of the README: feature → files.
fn readme_table() -> BTreeMap<String, Vec<String>> {
    let readme = std::fs::read_to_string(own_corpus::dir().join("README.md")).unwrap();
    let cell = |s: &str| s.trim().trim_matches('`').to_string();
    let mut table = BTreeMap::new();
    for line in readme.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.trim_matches('|').split('|').collect();
        let feature = cell(cells[0]);
        if feature.ends_with(".fcl") {
            continue; // the table of rejected files
        }
        assert_eq!(cells.len(), 3, "feature row with three cells: {line}");
        let files: Vec<String> = cells[2].split(',').map(cell).collect();
        assert!(
            table.insert(feature.clone(), files).is_none(),
            "{feature} listed twice"
        );
    }
    table
}

#[test]
fn the_readme_lists_exactly_the_recognised_features() {
    let table = readme_table();
    let listed: BTreeSet<&str> = table.keys().map(String::as_str).collect();
    let known: BTreeSet<&str> = FEATURES.iter().copied().collect();
    assert_eq!(listed, known);
}

#[test]
fn every_file_the_readme_lists_shows_its_feature() {
    let mut by_file = BTreeMap::new();
    for name in own_corpus::ACCEPTED {
        by_file.insert(name.to_string(), features(&own_corpus::read(name)));
    }
    for (feature, files) in readme_table() {
        assert!(!files.is_empty(), "{feature}: no file");
        for f in files {
            let seen = by_file
                .get(&f)
                .unwrap_or_else(|| panic!("{feature}: {f} is not an accepted corpus file"));
            assert!(
                seen.contains(feature.as_str()),
                "{f} does not show {feature}"
            );
        }
    }
}

#[test]
fn the_corpus_covers_every_feature() {
    let seen: BTreeSet<&str> = own_corpus::ACCEPTED
        .iter()
        .flat_map(|n| features(&own_corpus::read(n)))
        .collect();
    let missing: Vec<&&str> = FEATURES.iter().filter(|f| !seen.contains(**f)).collect();
    assert!(missing.is_empty(), "no corpus file shows {missing:?}");
}

/// The rejected files of the README are the rejected files of the test table.
#[test]
fn the_readme_lists_the_rejected_files() {
    let readme = std::fs::read_to_string(own_corpus::dir().join("README.md")).unwrap();
    let mut listed: Vec<String> = readme
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .next()
                .unwrap()
                .trim()
                .trim_matches('`')
                .to_string()
        })
        .filter(|n| n.ends_with(".fcl"))
        .collect();
    listed.sort();
    let mut expected: Vec<String> = own_corpus::REJECTED
        .iter()
        .map(|r| r.0.to_string())
        .collect();
    expected.sort();
    assert_eq!(listed, expected);
}
