//! `fcl eval FILE [--input TABLE]`: evaluate an FCL file on a table of inputs.
//!
//! TABLE is fuzzylite's `.fld` input format: whitespace-separated text whose first
//! line names input variables (in any order) and whose every further line is one
//! evaluation. Blank lines and lines starting with `#` are skipped. Numbers are
//! decimal or scientific; `nan`, `inf` and `-inf` are accepted in any case.
//!
//! The output is a header line with the input names then the output names, in
//! declaration order, then one row per input row. Rows are evaluated in order by
//! one engine, so `NC` keeps the previous row's value. Output is written as rows
//! are read, so `fcl eval` can also serve a program that talks to it over a pipe.

use fuzzy_dsl::{Engine, EngineOptions, FunctionBlock};
use std::io::{BufRead, BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `fcl eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The FCL file.
    file: PathBuf,
    /// Table of inputs (fuzzylite .fld format); `-` or absent reads stdin.
    #[arg(long, short, value_name = "TABLE")]
    input: Option<PathBuf>,
    /// Defuzzify with fuzzylite's N-sample midpoint rule instead of exactly.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    resolution: Option<u32>,
    /// Function block to evaluate (default: the first in the file).
    #[arg(long, value_name = "NAME")]
    block: Option<String>,
    /// Significant digits per value, 12 to 17.
    #[arg(long, value_name = "D", default_value_t = 15,
          value_parser = clap::value_parser!(u8).range(12..=17))]
    digits: u8,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    let loaded = match load_engine(&args.file, args.block.as_deref(), args.resolution) {
        Ok(l) => l,
        Err(message) => {
            eprint!("{message}");
            return ExitCode::FAILURE;
        }
    };
    let (origin, reader) = match open_table(args.input.as_deref()) {
        Ok(t) => t,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::FAILURE;
        }
    };
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    let mut engine = loaded.engine;
    match evaluate_table(&mut engine, reader, &origin, &mut out, args.digits) {
        Ok(()) => ExitCode::SUCCESS,
        Err(EvalError::Table(message)) => {
            let _ = out.flush();
            eprintln!("{message}");
            ExitCode::FAILURE
        }
        // A closed pipe (`fcl eval … | head`) is not an error of ours.
        Err(EvalError::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(EvalError::Io(e)) => {
            eprintln!("fcl eval: {e}");
            ExitCode::FAILURE
        }
    }
}

/// An engine compiled from a file, with the function block it came from.
pub(crate) struct Loaded {
    /// The compiled engine.
    pub engine: Engine,
    /// The function block (for RANGE and other facts the engine does not keep).
    pub block: FunctionBlock,
}

/// Reads, parses, validates and compiles `path`; prints warnings on stderr.
///
/// The error is the rendered diagnostics, ready to print.
pub(crate) fn load_engine(
    path: &Path,
    block: Option<&str>,
    resolution: Option<u32>,
) -> Result<Loaded, String> {
    let name = path.display().to_string();
    let src = std::fs::read_to_string(path)
        .map_err(|e| format!("{name}: error: cannot read file: {e}\n"))?;
    let (file, warnings) =
        fuzzy_dsl::load(&src).map_err(|diags| fuzzy_dsl::diag::render_all(&diags, &src, &name))?;
    eprint!("{}", fuzzy_dsl::diag::render_all(&warnings, &src, &name));
    let fb = match block {
        None => file
            .blocks
            .into_iter()
            .next()
            .ok_or_else(|| format!("{name}: error: the file has no FUNCTION_BLOCK\n"))?,
        Some(wanted) => {
            let names: Vec<String> = file.blocks.iter().map(|b| b.name.clone()).collect();
            file.blocks
                .into_iter()
                .find(|b| b.name == wanted)
                .ok_or_else(|| {
                    format!(
                        "{name}: error: no FUNCTION_BLOCK named `{wanted}` (the file has: {})\n",
                        names.join(", ")
                    )
                })?
        }
    };
    let options = EngineOptions {
        resolution: resolution.map(|r| r as usize),
        ..EngineOptions::default()
    };
    let engine = Engine::compile(&fb, &options)
        .map_err(|e| format!("{name}: error: cannot compile `{}`: {e}\n", fb.name))?;
    Ok(Loaded { engine, block: fb })
}

/// Opens TABLE, or stdin for `None` and `-`; returns the name to use in messages.
pub(crate) fn open_table(path: Option<&Path>) -> Result<(String, Box<dyn Read>), String> {
    match path {
        None => Ok(("<stdin>".into(), Box::new(std::io::stdin()))),
        Some(p) if p.as_os_str() == "-" => Ok(("<stdin>".into(), Box::new(std::io::stdin()))),
        Some(p) => {
            let name = p.display().to_string();
            let file = std::fs::File::open(p)
                .map_err(|e| format!("{name}: error: cannot read table: {e}"))?;
            Ok((name, Box::new(file)))
        }
    }
}

/// Why evaluating a table stopped.
pub(crate) enum EvalError {
    /// The table is malformed; the message names the line.
    Table(String),
    /// Reading or writing failed.
    Io(std::io::Error),
}

impl From<std::io::Error> for EvalError {
    fn from(e: std::io::Error) -> Self {
        EvalError::Io(e)
    }
}

/// How the columns of a table map onto the engine's inputs.
pub(crate) struct Columns {
    /// `input_of[c]`: the engine input index of table column `c`.
    input_of: Vec<usize>,
    /// The 1-based line number of the header (for messages).
    pub header_line: usize,
}

impl Columns {
    /// Reads the header line: every input exactly once, nothing else.
    pub(crate) fn from_header(
        engine: &Engine,
        header: &str,
        origin: &str,
        line_no: usize,
    ) -> Result<Columns, String> {
        let inputs = engine.input_names();
        let err = |msg: String| format!("{origin}:{line_no}: error: {msg}");
        let mut input_of = Vec::new();
        let mut seen = vec![false; inputs.len()];
        for name in header.split_whitespace() {
            let index = match engine.input_index(name) {
                Some(i) => i,
                None if engine.output_index(name).is_some() => {
                    return Err(err(format!(
                        "`{name}` is an output variable; the table's columns must be input \
                         variables ({})",
                        inputs.join(", ")
                    )))
                }
                None => {
                    let hint = closest(name, inputs)
                        .map(|s| format!("; did you mean `{s}`?"))
                        .unwrap_or_default();
                    return Err(err(format!(
                        "unknown input variable `{name}` (inputs: {}){hint}",
                        inputs.join(", ")
                    )));
                }
            };
            if std::mem::replace(&mut seen[index], true) {
                return Err(err(format!("column `{name}` appears twice")));
            }
            input_of.push(index);
        }
        let missing: Vec<&str> = inputs
            .iter()
            .zip(&seen)
            .filter(|(_, &s)| !s)
            .map(|(n, _)| n.as_str())
            .collect();
        if !missing.is_empty() {
            return Err(err(format!(
                "no column for input variable{} {}",
                if missing.len() > 1 { "s" } else { "" },
                missing
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        Ok(Columns {
            input_of,
            header_line: line_no,
        })
    }

    /// Parses one data row into `inputs` (engine order).
    pub(crate) fn read_row(
        &self,
        engine: &Engine,
        line: &str,
        origin: &str,
        line_no: usize,
        inputs: &mut [f64],
    ) -> Result<(), String> {
        let err = |msg: String| format!("{origin}:{line_no}: error: {msg}");
        let mut count = 0;
        for (c, field) in line.split_whitespace().enumerate() {
            count += 1;
            let Some(&index) = self.input_of.get(c) else {
                continue;
            };
            inputs[index] = parse_number(field).ok_or_else(|| {
                err(format!(
                    "`{field}` is not a number (field {}, column `{}`)",
                    c + 1,
                    engine.input_names()[index]
                ))
            })?;
        }
        if count != self.input_of.len() {
            return Err(err(format!(
                "the row has {count} field{}, the header on line {} has {}",
                if count == 1 { "" } else { "s" },
                self.header_line,
                self.input_of.len()
            )));
        }
        Ok(())
    }
}

/// The candidate closest to `name`, if it is close enough to be a likely typo.
fn closest<'a>(name: &str, candidates: &'a [String]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (strsim::jaro_winkler(name, c), c))
        .filter(|(score, _)| *score > 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c.as_str())
}

/// Parses a table number: Rust float syntax plus `nan`/`inf` in any case and sign.
pub(crate) fn parse_number(field: &str) -> Option<f64> {
    let lower = field.to_ascii_lowercase();
    match lower.trim_start_matches(['+', '-']) {
        "nan" => Some(f64::NAN),
        "inf" | "infinity" => Some(if lower.starts_with('-') {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        }),
        _ => field.parse().ok(),
    }
}

/// Whether a table line carries nothing (blank or a `#` comment).
pub(crate) fn is_skipped(line: &str) -> bool {
    let t = line.trim();
    t.is_empty() || t.starts_with('#')
}

/// Formats `v` with `digits` significant digits: fixed notation for magnitudes in
/// [1e-5, 10^digits), scientific otherwise; `nan`, `inf`, `-inf` for the rest.
pub(crate) fn format_value(v: f64, digits: u8) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let v = if v == 0.0 { 0.0 } else { v }; // no `-0`
    let precision = usize::from(digits.max(1)) - 1;
    let sci = format!("{v:.precision$e}");
    let exponent: i32 = sci
        .rsplit_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    if (-5..i32::from(digits)).contains(&exponent) {
        let decimals = (precision as i32 - exponent) as usize;
        format!("{v:.decimals$}")
    } else {
        sci
    }
}

/// Evaluates every row of `table` in order, writing the header and one line per row.
pub(crate) fn evaluate_table(
    engine: &mut Engine,
    table: impl Read,
    origin: &str,
    out: &mut impl Write,
    digits: u8,
) -> Result<(), EvalError> {
    let mut reader = BufReader::new(table);
    let mut bytes = Vec::new();
    let mut line_no = 0;
    let mut columns = None;
    let mut inputs = vec![f64::NAN; engine.input_names().len()];
    let mut outputs = vec![f64::NAN; engine.output_names().len()];
    let mut text = String::new();
    loop {
        // Flush before blocking on input, so a program that writes one row at a
        // time over a pipe sees each result before it sends the next row.
        if reader.buffer().is_empty() {
            out.flush()?;
        }
        bytes.clear();
        if reader.read_until(b'\n', &mut bytes)? == 0 {
            break;
        }
        line_no += 1;
        let line = std::str::from_utf8(&bytes).map_err(|_| {
            EvalError::Table(format!(
                "{origin}:{line_no}: error: the line is not valid UTF-8"
            ))
        })?;
        if is_skipped(line) {
            continue;
        }
        let Some(cols) = &columns else {
            columns = Some(
                Columns::from_header(engine, line, origin, line_no).map_err(EvalError::Table)?,
            );
            let names: Vec<&str> = engine
                .input_names()
                .iter()
                .chain(engine.output_names())
                .map(String::as_str)
                .collect();
            writeln!(out, "{}", names.join(" "))?;
            continue;
        };
        cols.read_row(engine, line, origin, line_no, &mut inputs)
            .map_err(EvalError::Table)?;
        engine.evaluate(&inputs, &mut outputs);
        text.clear();
        for (i, v) in inputs.iter().chain(&outputs).enumerate() {
            if i > 0 {
                text.push(' ');
            }
            text.push_str(&format_value(*v, digits));
        }
        writeln!(out, "{text}")?;
    }
    out.flush()?;
    if columns.is_none() {
        return Err(EvalError::Table(format!(
            "{origin}:{}: error: the table is empty; its first line must name the input \
             variables ({})",
            line_no.max(1),
            engine.input_names().join(", ")
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_with_the_requested_significant_digits() {
        assert_eq!(format_value(0.75, 12), "0.750000000000");
        assert_eq!(format_value(-124.142364909, 15), "-124.142364909000");
        assert_eq!(format_value(1.0 / 3.0, 12), "0.333333333333");
        assert_eq!(format_value(0.0, 12), "0.00000000000");
        assert_eq!(format_value(-0.0, 12), "0.00000000000");
        assert_eq!(format_value(1.5e-7, 12), "1.50000000000e-7");
        assert_eq!(format_value(2.5e20, 12), "2.50000000000e20");
        assert_eq!(format_value(f64::NAN, 12), "nan");
        assert_eq!(format_value(f64::NEG_INFINITY, 12), "-inf");
        // Rounding that carries into a new digit keeps the digit count.
        assert_eq!(format_value(9.9999999999999, 12), "10.0000000000");
    }

    #[test]
    fn every_formatted_value_reads_back_within_its_precision() {
        for &v in &[
            0.1,
            2.0 / 3.0,
            123456.789,
            1e-5,
            9.87654321e-6,
            -3.3e33,
            7.0,
        ] {
            for d in 12..=17u8 {
                let back: f64 = format_value(v, d).parse().unwrap();
                assert!(
                    (back - v).abs() <= v.abs() * 10f64.powi(1 - i32::from(d)),
                    "{v} {d}"
                );
            }
        }
        assert_eq!(format_value(0.1, 17).parse::<f64>().unwrap(), 0.1);
    }

    #[test]
    fn parses_fuzzylite_numbers() {
        assert!(parse_number("nan").unwrap().is_nan());
        assert!(parse_number("-nan").unwrap().is_nan());
        assert_eq!(parse_number("-inf"), Some(f64::NEG_INFINITY));
        assert_eq!(parse_number("1e-3"), Some(1e-3));
        assert_eq!(parse_number("0.25"), Some(0.25));
        assert_eq!(parse_number("1,5"), None);
        assert_eq!(parse_number("x"), None);
    }
}
