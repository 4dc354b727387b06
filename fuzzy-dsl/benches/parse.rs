//! Parsing speed on a generated 10,000-rule file (IEC style and fuzzylite style).
//!
//! `cargo bench -p fuzzy-dsl --bench parse` prints the throughput in MiB/s of the
//! generated source (wall clock, so run it on an otherwise idle machine; the
//! `_cpu_time` group counts only the benchmark thread's CPU time). `parse` is
//! [`fuzzy_dsl::parse::parse`], text to the typed model with spans;
//! `parse_and_validate` is [`fuzzy_dsl::load`], what `fcl check` runs. The model
//! is dropped outside the timed part: freeing it is not parsing. To compare two
//! builds on a busy machine, save a baseline with the first (`-- --save-baseline
//! before`) and run the second with `-- --baseline before`.

use criterion::{black_box, criterion_main, Criterion, Throughput};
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

/// Thread CPU time: on a shared machine the wall clock also counts other
/// processes' turns; this counts only the time the benchmark thread ran.
mod cpu {
    use criterion::measurement::{Measurement, ValueFormatter};
    use criterion::Throughput;

    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }

    extern "C" {
        fn clock_gettime(clock: i32, out: *mut Timespec) -> i32;
    }

    /// `CLOCK_THREAD_CPUTIME_ID` on Linux.
    const THREAD_CPUTIME: i32 = 3;

    fn now_ns() -> f64 {
        let mut t = Timespec { sec: 0, nsec: 0 };
        // SAFETY: `t` is a valid, writable timespec with the C layout; the clock id is a
        // Linux constant and the call writes nothing else.
        let rc = unsafe { clock_gettime(THREAD_CPUTIME, &mut t) };
        assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
        t.sec as f64 * 1e9 + t.nsec as f64
    }

    /// CPU time of the measuring thread, in nanoseconds.
    pub struct CpuTime;

    impl Measurement for CpuTime {
        type Intermediate = f64;
        type Value = f64;
        fn start(&self) -> f64 {
            now_ns()
        }
        fn end(&self, start: f64) -> f64 {
            now_ns() - start
        }
        fn add(&self, a: &f64, b: &f64) -> f64 {
            a + b
        }
        fn zero(&self) -> f64 {
            0.0
        }
        fn to_f64(&self, v: &f64) -> f64 {
            *v
        }
        fn formatter(&self) -> &dyn ValueFormatter {
            &Format
        }
    }

    struct Format;

    impl ValueFormatter for Format {
        fn scale_values(&self, typical: f64, values: &mut [f64]) -> &'static str {
            let (div, unit) = if typical < 1e3 {
                (1.0, "ns")
            } else if typical < 1e6 {
                (1e3, "µs")
            } else if typical < 1e9 {
                (1e6, "ms")
            } else {
                (1e9, "s")
            };
            values.iter_mut().for_each(|v| *v /= div);
            match unit {
                "ns" => "ns (cpu)",
                "µs" => "µs (cpu)",
                "ms" => "ms (cpu)",
                _ => "s (cpu)",
            }
        }

        fn scale_throughputs(
            &self,
            _typical: f64,
            t: &Throughput,
            values: &mut [f64],
        ) -> &'static str {
            let per_iter = match *t {
                Throughput::Bytes(b) | Throughput::BytesDecimal(b) => b as f64,
                Throughput::Elements(e) => e as f64,
            };
            values
                .iter_mut()
                .for_each(|v| *v = per_iter * 1e9 / *v / (1024.0 * 1024.0));
            "MiB/s (cpu)"
        }

        fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
            "ns"
        }
    }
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
            b.iter_with_large_drop(|| fuzzy_dsl::parse::parse(black_box(&src)));
        });
        g.bench_function("parse_and_validate", |b| {
            b.iter_with_large_drop(|| fuzzy_dsl::load(black_box(&src)));
        });
        g.finish();
    }
}

/// The same parse, timed by thread CPU time (the figure to quote on a busy machine).
fn bench_cpu(c: &mut Criterion<cpu::CpuTime>) {
    let src = generate(10_000, false);
    assert!(
        fuzzy_dsl::parse::parse(&src).is_ok(),
        "the generated file parses"
    );
    let mut g = c.benchmark_group("parse_10000_rules_iec_cpu_time");
    g.throughput(Throughput::Bytes(src.len() as u64));
    g.sample_size(20);
    g.bench_function("parse", |b| {
        b.iter_with_large_drop(|| fuzzy_dsl::parse::parse(black_box(&src)));
    });
    g.finish();
}

// A private module: criterion_group! makes `pub fn`s without docs, which
// missing_docs would flag at the crate root.
mod groups {
    use super::{cpu, Criterion};
    criterion::criterion_group!(benches, super::bench);
    criterion::criterion_group! {
        name = cpu_benches;
        config = Criterion::default().with_measurement(cpu::CpuTime);
        targets = super::bench_cpu
    }
}
criterion_main!(groups::benches, groups::cpu_benches);
