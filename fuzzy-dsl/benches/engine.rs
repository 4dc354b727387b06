//! Criterion benchmarks of `Engine::evaluate`.
//!
//! * `navigation`: the robot's navigation controller (`rules/navigation.fcl`,
//!   5 inputs, 2 outputs), exact and at fuzzylite's resolution 100;
//! * `fuzzylite/<example>`: Mamdani examples shipped with the Debian package
//!   `fuzzylite`, exact (skipped when the package is not installed).
//!
//! Inputs are 1,024 fixed pseudo-random rows inside each input's RANGE, cycled.
//! Run: `cargo bench -p fuzzy-dsl --bench engine`.

use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};
use fuzzy_dsl::{Engine, EngineOptions};
use std::hint::black_box;

fn rows(engine: &Engine, ranges: &[(f64, f64)], n: usize) -> Vec<Vec<f64>> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            (0..engine.input_names().len())
                .map(|i| {
                    let (lo, hi) = ranges[i];
                    lo + (hi - lo) * next()
                })
                .collect()
        })
        .collect()
}

fn input_ranges(src: &str) -> Vec<(f64, f64)> {
    let (file, _) = fuzzy_dsl::load(src).expect("valid FCL");
    file.blocks[0]
        .inputs()
        .map(|v| v.range.unwrap_or((0.0, 1.0)))
        .collect()
}

fn bench_engine(c: &mut Criterion, group: &str, name: &str, src: &str, opts: &EngineOptions) {
    let mut engine = Engine::from_fcl_with(src, opts).expect("compiles");
    let data = rows(&engine, &input_ranges(src), 1024);
    let mut out = vec![0.0; engine.output_names().len()];
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(1));
    let mut i = 0usize;
    g.bench_function(BenchmarkId::from_parameter(name), |b| {
        b.iter(|| {
            engine.evaluate(black_box(&data[i & 1023]), &mut out);
            i = i.wrapping_add(1);
            black_box(&out);
        });
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    let nav = include_str!("../../rules/navigation.fcl");
    bench_engine(c, "navigation", "exact", nav, &EngineOptions::default());
    bench_engine(
        c,
        "navigation",
        "resolution-100",
        nav,
        &EngineOptions {
            resolution: Some(100),
            ..Default::default()
        },
    );
    let dir = std::path::Path::new("/usr/share/doc/fuzzylite/examples/mamdani");
    for ex in ["SimpleDimmer", "ObstacleAvoidance", "Laundry", "AllTerms"] {
        let path = dir.join(format!("{ex}.fcl"));
        if let Ok(src) = std::fs::read_to_string(&path) {
            if Engine::from_fcl(&src).is_ok() {
                bench_engine(c, "fuzzylite", ex, &src, &EngineOptions::default());
            }
        }
    }
}

// A private module: criterion_group! makes `pub fn`s without docs, which
// missing_docs would flag at the crate root.
mod groups {
    use super::Criterion;
    criterion::criterion_group! {
        name = engine;
        config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
        targets = super::benches
    }
}
criterion_main!(groups::engine);
