//! Parsing speed on a generated 10,000-rule file (IEC style and fuzzylite style).
//!
//! `cargo bench -p fuzzy-dsl --bench parse` prints the throughput in MiB/s (wall
//! clock, so run it on an otherwise idle machine). The model is dropped outside
//! the timed part: freeing it is not parsing.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use std::fmt::Write as _;

const INPUTS: usize = 6;
const TERMS: [&str; 5] = ["very_low", "low", "medium", "high", "very_high"];

/// A function block with `rules` rules over six inputs and two outputs. IEC
/// style: upper-case keywords, `;` after rules; fuzzylite style: lower-case rule
/// words, `and` between conclusions, no `;`.
pub fn generate_pub(rules: usize, fuzzylite: bool) -> String {
    generate(rules, fuzzylite)
}

fn generate(rules: usize, fuzzylite: bool) -> String {
    let mut s = String::from(
        "(* generated for the parser benchmark *)\nFUNCTION_BLOCK bench\n\nVAR_INPUT\n",
    );
    for i in 0..INPUTS {
        let _ = writeln!(s, "    x{i} : REAL;");
    }
    s.push_str("END_VAR\n\nVAR_OUTPUT\n    y0 : REAL;\n    y1 : REAL;\nEND_VAR\n\n");
    for i in 0..INPUTS {
        let _ = writeln!(s, "FUZZIFY x{i}\n    RANGE := (0.000 .. 1.000);");
        for (k, t) in TERMS.iter().enumerate() {
            let c = k as f64 / 4.0;
            let _ = writeln!(
                s,
                "    TERM {t} := TRIAN {:.3} {c:.3} {:.3};",
                c - 0.25,
                c + 0.25
            );
        }
        s.push_str("END_FUZZIFY\n\n");
    }
    for o in 0..2 {
        let _ = writeln!(s, "DEFUZZIFY y{o}\n    RANGE := (0.000 .. 1.000);");
        for (k, t) in TERMS.iter().enumerate() {
            let c = k as f64 / 4.0;
            let _ = writeln!(
                s,
                "    TERM {t} := ({:.3}, 0) ({c:.3}, 1) ({:.3}, 0);",
                c - 0.25,
                c + 0.25
            );
        }
        s.push_str("    METHOD : COG;\n    ACCU : MAX;\n    DEFAULT := 0.5;\nEND_DEFUZZIFY\n\n");
    }
    s.push_str("RULEBLOCK rules\n    AND : MIN;\n    OR : MAX;\n    ACT : MIN;\n");
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    for r in 1..=rules {
        let (kw_if, kw_is, kw_and, kw_or, kw_not, kw_then) = if fuzzylite {
            ("if", "is", "and", "or", "not", "then")
        } else {
            ("IF", "IS", "AND", "OR", "NOT", "THEN")
        };
        let _ = write!(s, "    RULE {r} : {kw_if} ");
        let n = 2 + next(3);
        for k in 0..n {
            if k > 0 {
                s.push_str(if next(4) == 0 { kw_or } else { kw_and });
                s.push(' ');
            }
            let (v, t) = (next(INPUTS), TERMS[next(5)]);
            match next(6) {
                0 => {
                    let _ = write!(s, "x{v} {kw_is} {kw_not} {t} ");
                }
                1 if !fuzzylite => {
                    let _ = write!(s, "{kw_not} (x{v} {kw_is} {t}) ");
                }
                1 => {
                    let _ = write!(s, "x{v} {kw_is} very {t} ");
                }
                _ => {
                    let _ = write!(s, "x{v} {kw_is} {t} ");
                }
            }
        }
        let _ = write!(s, "{kw_then} y0 {kw_is} {}", TERMS[next(5)]);
        if next(2) == 0 {
            let sep = if fuzzylite { " and" } else { "," };
            let _ = write!(s, "{sep} y1 {kw_is} {}", TERMS[next(5)]);
        }
        if next(3) == 0 {
            let _ = write!(s, " WITH 0.{}", 1 + next(9));
        }
        s.push_str(if fuzzylite { "\n" } else { ";\n" });
    }
    s.push_str("END_RULEBLOCK\n\nEND_FUNCTION_BLOCK\n");
    s
}

fn bench(c: &mut Criterion) {
    for (name, fuzzylite) in [("iec", false), ("fuzzylite", true)] {
        let src = generate(10_000, fuzzylite);
        let file = fuzzy_dsl::parse::parse(&src).expect("the generated file parses");
        assert_eq!(file.blocks[0].rule_blocks[0].rules.len(), 10_000);
        let mut g = c.benchmark_group(format!("parse_10000_rules_{name}"));
        g.throughput(Throughput::Bytes(src.len() as u64));
        g.sample_size(20);
        g.bench_function("parse", |b| {
            b.iter_with_large_drop(|| fuzzy_dsl::parse::parse(black_box(&src)))
        });
        g.bench_function("parse_and_validate", |b| {
            b.iter_with_large_drop(|| fuzzy_dsl::load(black_box(&src)))
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
