//! `fcl bench FILE [--input TABLE] [--seconds S]`: time the evaluator.
//!
//! The rows come from TABLE (fuzzylite `.fld` input format, as for `fcl eval`) or,
//! without one, are drawn uniformly within each input's RANGE from a seeded
//! generator. They are evaluated in order, over and over, by one engine for S
//! seconds after a short warm-up; the report gives nanoseconds per evaluation and
//! evaluations per second.

use crate::eval::{is_skipped, load_engine, open_table, Columns};
use std::hint::black_box;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Arguments of `fcl bench`.
#[derive(clap::Args)]
pub struct Args {
    /// The FCL file.
    file: PathBuf,
    /// Table of inputs (fuzzylite .fld format); `-` reads stdin. Default: random rows.
    #[arg(long, short, value_name = "TABLE")]
    input: Option<PathBuf>,
    /// How long to measure, in seconds.
    #[arg(long, value_name = "S", default_value_t = 2.0)]
    seconds: f64,
    /// Defuzzify with fuzzylite's N-sample midpoint rule instead of exactly.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    resolution: Option<u32>,
    /// Function block to evaluate (default: the first in the file).
    #[arg(long, value_name = "NAME")]
    block: Option<String>,
    /// Number of random rows when no TABLE is given.
    #[arg(long, value_name = "N", default_value_t = 1000,
          value_parser = clap::value_parser!(u32).range(1..))]
    rows: u32,
    /// Seed of the random rows.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Evaluate exactly N passes over the rows, without warm-up, instead of
    /// timing for --seconds (for instruction counts under
    /// `valgrind --tool=callgrind`, which do not depend on the machine's load).
    #[arg(long, value_name = "N", conflicts_with = "seconds",
          value_parser = clap::value_parser!(u64).range(1..))]
    passes: Option<u64>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    match bench(&args) {
        Ok(report) => {
            print!("{report}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprint!("{message}");
            if !message.ends_with('\n') {
                eprintln!();
            }
            ExitCode::FAILURE
        }
    }
}

fn bench(args: &Args) -> Result<String, String> {
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 86_400.0) {
        return Err(format!(
            "fcl bench: error: --seconds must be in (0, 86400], got {}",
            args.seconds
        ));
    }
    let loaded = load_engine(&args.file, args.block.as_deref(), args.resolution)?;
    let mut engine = loaded.engine;
    let n_in = engine.input_names().len();
    let (rows, source) = match &args.input {
        Some(path) => {
            let (origin, reader) = open_table(Some(path))?;
            let rows = read_rows(&engine, reader, &origin)?;
            (rows, format!("rows from {origin}"))
        }
        None => {
            let ranges = input_ranges(&loaded.block, engine.input_names())?;
            let rows = random_rows(&ranges, args.rows as usize, args.seed);
            (
                rows,
                format!("random rows within RANGE, seed {}", args.seed),
            )
        }
    };
    let n_rows = rows.len().checked_div(n_in).unwrap_or(0);
    if n_rows == 0 && n_in > 0 {
        return Err("fcl bench: error: the table has no rows".into());
    }
    let mut outputs = vec![0.0; engine.output_names().len()];
    // Evaluate whole passes over the table, at least this many evaluations
    // between clock reads so that reading the clock costs nothing measurable.
    let batch = n_rows.max(1024);
    let pass = |engine: &mut fuzzy_dsl::Engine, outputs: &mut [f64]| {
        let mut done = 0;
        while done < batch {
            if n_in == 0 {
                engine.evaluate(&[], outputs);
                done += 1;
            } else {
                for row in rows.chunks_exact(n_in) {
                    engine.evaluate(black_box(row), outputs);
                    black_box(&*outputs);
                }
                done += n_rows;
            }
        }
        done as u64
    };

    let mut evaluations = 0u64;
    let elapsed = if let Some(passes) = args.passes {
        let start = Instant::now();
        for _ in 0..passes {
            evaluations += pass(&mut engine, &mut outputs);
        }
        start.elapsed()
    } else {
        let warm_up = Duration::from_secs_f64((args.seconds * 0.1).min(0.5));
        let start = Instant::now();
        while start.elapsed() < warm_up {
            pass(&mut engine, &mut outputs);
        }
        let budget = Duration::from_secs_f64(args.seconds);
        let start = Instant::now();
        loop {
            evaluations += pass(&mut engine, &mut outputs);
            let t = start.elapsed();
            if t >= budget {
                break t;
            }
        }
    };
    let secs = elapsed.as_secs_f64();
    let ns = secs * 1e9 / evaluations as f64;
    Ok(format!(
        "file: {}\n\
         inputs: {n_in}, outputs: {}, {n_rows} {source}\n\
         resolution: {}\n\
         evaluations: {evaluations} in {secs:.3} s\n\
         ns per evaluation: {ns:.1}\n\
         evaluations per second: {:.0}\n",
        args.file.display(),
        engine.output_names().len(),
        args.resolution
            .map_or_else(|| "exact".to_owned(), |r| r.to_string()),
        evaluations as f64 / secs,
    ))
}

/// Reads a whole table into a flat row-major buffer in engine input order.
fn read_rows(
    engine: &fuzzy_dsl::Engine,
    reader: Box<dyn std::io::Read>,
    origin: &str,
) -> Result<Vec<f64>, String> {
    let reader = BufReader::new(reader);
    let mut columns: Option<Columns> = None;
    let mut row = vec![0.0; engine.input_names().len()];
    let mut rows = Vec::new();
    for (i, line) in reader.lines().enumerate() {
        let line_no = i + 1;
        let line = line.map_err(|e| format!("{origin}:{line_no}: error: {e}"))?;
        if is_skipped(&line) {
            continue;
        }
        match &columns {
            None => columns = Some(Columns::from_header(engine, &line, origin, line_no)?),
            Some(cols) => {
                cols.read_row(engine, &line, origin, line_no, &mut row)?;
                rows.extend_from_slice(&row);
            }
        }
    }
    if columns.is_none() {
        return Err(format!(
            "{origin}: error: the table is empty; its first line must name the input variables"
        ));
    }
    Ok(rows)
}

/// The finite RANGE of every input, in engine order.
fn input_ranges(
    block: &fuzzy_dsl::FunctionBlock,
    names: &[String],
) -> Result<Vec<(f64, f64)>, String> {
    names
        .iter()
        .map(|name| match block.variable(name).and_then(|v| v.range) {
            Some((lo, hi)) if lo.is_finite() && hi.is_finite() && lo <= hi => Ok((lo, hi)),
            _ => Err(format!(
                "fcl bench: error: input `{name}` has no finite RANGE to draw random rows \
                 from; pass --input TABLE"
            )),
        })
        .collect()
}

/// `n` rows drawn uniformly within `ranges` (splitmix64, so every platform agrees).
fn random_rows(ranges: &[(f64, f64)], n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut rows = Vec::with_capacity(n * ranges.len());
    for _ in 0..n {
        for &(lo, hi) in ranges {
            rows.push(lo + (hi - lo) * next());
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_rows_stay_in_range_and_depend_on_the_seed() {
        let ranges = [(0.0, 1.0), (-5.0, 5.0)];
        let a = random_rows(&ranges, 500, 7);
        assert_eq!(a.len(), 1000);
        for row in a.chunks_exact(2) {
            assert!((0.0..1.0).contains(&row[0]));
            assert!((-5.0..5.0).contains(&row[1]));
        }
        assert_eq!(a, random_rows(&ranges, 500, 7));
        assert_ne!(a, random_rows(&ranges, 500, 8));
    }
}
