//! `fcl eval` and `fcl bench` from the outside: the table format, the output
//! format, NC across rows, and every table error with its line number.

use fuzzy_dsl::{Engine, EngineOptions};
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// Two inputs, two outputs; `heat` keeps its previous value when no rule fires.
const FCL: &str = "FUNCTION_BLOCK room
VAR_INPUT
    temp : REAL;
    hum : REAL;
END_VAR
VAR_OUTPUT
    heat : REAL;
    fan : REAL;
END_VAR
FUZZIFY temp
    TERM cold := (0, 1) (10, 1) (15, 0);
    TERM warm := (12, 0) (20, 1) (28, 0);
    RANGE := (0 .. 40);
END_FUZZIFY
FUZZIFY hum
    TERM dry := (0, 1) (40, 0);
    TERM wet := (30, 0) (80, 1);
    RANGE := (0 .. 100);
END_FUZZIFY
DEFUZZIFY heat
    TERM low := (0, 1) (50, 0);
    TERM high := (30, 0) (100, 1);
    METHOD : COG;
    DEFAULT := NC;
    RANGE := (0 .. 100);
END_DEFUZZIFY
DEFUZZIFY fan
    TERM slow := (0, 1) (60, 0);
    TERM quick := (40, 0) (100, 1);
    METHOD : COG;
    DEFAULT := 0;
    RANGE := (0 .. 100);
END_DEFUZZIFY
RULEBLOCK r
    AND : MIN;
    ACT : MIN;
    ACCU : MAX;
    RULE 1 : IF temp IS cold THEN heat IS high;
    RULE 2 : IF temp IS warm THEN heat IS low;
    RULE 3 : IF hum IS wet THEN fan IS quick;
    RULE 4 : IF hum IS dry AND temp IS warm THEN fan IS slow;
END_RULEBLOCK
END_FUNCTION_BLOCK
";

fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("eval_cli");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn fcl(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run fcl");
    let mut pipe = child.stdin.take().unwrap();
    // fcl may exit before reading its input (a bad rule file): ignore a closed pipe.
    let _ = pipe.write_all(stdin.unwrap_or("").as_bytes());
    drop(pipe);
    child.wait_with_output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// The library's answer for `rows` of (temp, hum), evaluated in order.
fn expected(rows: &[(f64, f64)], resolution: Option<usize>) -> Vec<[f64; 2]> {
    let (file, _) = fuzzy_dsl::load(FCL).expect("valid FCL");
    let options = EngineOptions {
        resolution,
        ..EngineOptions::default()
    };
    let mut engine = Engine::compile(&file.blocks[0], &options).expect("compiles");
    let (t, h) = (
        engine.input_index("temp").unwrap(),
        engine.input_index("hum").unwrap(),
    );
    rows.iter()
        .map(|&(temp, hum)| {
            let mut x = [0.0; 2];
            x[t] = temp;
            x[h] = hum;
            let mut y = [0.0; 2];
            engine.evaluate(&x, &mut y);
            [
                y[engine.output_index("heat").unwrap()],
                y[engine.output_index("fan").unwrap()],
            ]
        })
        .collect()
}

fn parse_field(f: &str) -> f64 {
    if f == "nan" {
        f64::NAN
    } else {
        f.parse()
            .unwrap_or_else(|_| panic!("bad output field `{f}`"))
    }
}

fn significant_digits(field: &str) -> usize {
    let mantissa = field.split(['e', 'E']).next().unwrap();
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    digits.trim_start_matches('0').len().max(
        // all-zero values: count the zeros after the point
        if digits.chars().all(|c| c == '0') {
            digits.len()
        } else {
            0
        },
    )
}

#[test]
fn evaluates_a_table_with_columns_in_any_order() {
    let rules = scratch("room.fcl", FCL);
    // Columns swapped relative to the declaration; a comment and a blank line.
    let table = scratch(
        "swapped.fld",
        "hum temp\n# a comment line\n50 5\n\n10 20\n90.5 13.25\n",
    );
    let out = fcl(
        &[
            "eval",
            rules.to_str().unwrap(),
            "--input",
            table.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("temp hum heat fan"));
    let rows = [(5.0, 50.0), (20.0, 10.0), (13.25, 90.5)];
    let want = expected(&rows, None);
    let got: Vec<Vec<&str>> = lines.map(|l| l.split(' ').collect()).collect();
    assert_eq!(got.len(), rows.len(), "{text}");
    for ((fields, &(temp, hum)), w) in got.iter().zip(&rows).zip(&want) {
        assert_eq!(fields.len(), 4, "{text}");
        assert_eq!(parse_field(fields[0]), temp);
        assert_eq!(parse_field(fields[1]), hum);
        for (field, &value) in fields[2..].iter().zip(w) {
            assert!(significant_digits(field) >= 12, "`{field}` has < 12 digits");
            let back = parse_field(field);
            assert!(
                (back - value).abs() <= 1e-13 * value.abs().max(1.0),
                "{field} vs {value}"
            );
        }
    }
}

#[test]
fn reads_stdin_and_keeps_nc_across_rows() {
    let rules = scratch("room_nc.fcl", FCL);
    // temp = 40 fires no heat rule: row 1 has no previous value (nan), row 3
    // keeps row 2's value. fan has DEFAULT := 0.
    let out = fcl(
        &["eval", rules.to_str().unwrap()],
        Some("temp hum\n40 50\n5 50\n40 35\n"),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(' ').map(parse_field).collect())
        .collect();
    assert_eq!(rows.len(), 3, "{text}");
    assert!(text.lines().nth(1).unwrap().contains(" nan "), "{text}");
    assert!(rows[0][2].is_nan());
    assert!(rows[1][2] > 50.0, "{text}");
    assert_eq!(
        rows[2][2], rows[1][2],
        "NC must keep the previous row's value\n{text}"
    );
    let want = expected(&[(40.0, 50.0), (5.0, 50.0), (40.0, 35.0)], None);
    assert!((rows[2][3] - want[2][1]).abs() < 1e-12);
}

#[test]
fn resolution_selects_fuzzylite_sampling() {
    let rules = scratch("room_res.fcl", FCL);
    let input = "temp hum\n13 35\n";
    let exact = fcl(&["eval", rules.to_str().unwrap()], Some(input));
    let sampled = fcl(
        &[
            "eval",
            rules.to_str().unwrap(),
            "--resolution",
            "100",
            "--digits",
            "17",
        ],
        Some(input),
    );
    assert!(exact.status.success() && sampled.status.success());
    let heat =
        |o: &Output| parse_field(stdout(o).lines().nth(1).unwrap().split(' ').nth(2).unwrap());
    let want = expected(&[(13.0, 35.0)], Some(100))[0][0];
    assert_eq!(heat(&sampled), want, "17 digits read back exactly");
    assert_ne!(heat(&exact), heat(&sampled));
    let zero = fcl(
        &["eval", rules.to_str().unwrap(), "--resolution", "0"],
        Some(input),
    );
    assert!(!zero.status.success());
}

/// Runs `fcl eval` on `table` from stdin; expects exit 1 and `needles` in stderr.
fn assert_table_error(table: &str, needles: &[&str]) {
    let rules = scratch("room_err.fcl", FCL);
    let out = fcl(&["eval", rules.to_str().unwrap()], Some(table));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "table {table:?}: {err}");
    for n in needles {
        assert!(
            err.contains(n),
            "table {table:?}: stderr lacks `{n}`:\n{err}"
        );
    }
}

#[test]
fn table_errors_name_the_line_and_exit_1() {
    assert_table_error(
        "temp\n1\n",
        &["<stdin>:1:", "no column for input variable `hum`"],
    );
    assert_table_error(
        "temp humm\n1 2\n",
        &[
            "<stdin>:1:",
            "unknown input variable `humm`",
            "did you mean `hum`",
        ],
    );
    assert_table_error(
        "temp hum heat\n",
        &["<stdin>:1:", "`heat` is an output variable"],
    );
    assert_table_error("temp hum temp\n", &["<stdin>:1:", "`temp` appears twice"]);
    assert_table_error(
        "temp hum\n1 2\n\n3\n",
        &["<stdin>:4:", "1 field", "header on line 1 has 2"],
    );
    assert_table_error("temp hum\n1 2 3\n", &["<stdin>:2:", "3 fields"]);
    assert_table_error(
        "# header next\ntemp hum\n1 2\n1 x2\n",
        &["<stdin>:4:", "`x2` is not a number", "column `hum`"],
    );
    assert_table_error(
        "temp hum\n1,5 2\n",
        &["<stdin>:2:", "`1,5` is not a number"],
    );
    assert_table_error("", &["the table is empty"]);
    let latin1 = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("eval_cli/latin1.fld");
    std::fs::write(&latin1, b"temp hum\n1 2\n3 \xb04\n").unwrap();
    let rules = scratch("room_latin1.fcl", FCL);
    let out = fcl(
        &[
            "eval",
            rules.to_str().unwrap(),
            "--input",
            latin1.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("latin1.fld:3: error: the line is not valid UTF-8"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn file_errors_exit_1() {
    let rules = scratch("room_files.fcl", FCL);
    let out = fcl(
        &[
            "eval",
            rules.to_str().unwrap(),
            "--input",
            "/nonexistent/t.fld",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("/nonexistent/t.fld"),
        "{}",
        stderr(&out)
    );
    let out = fcl(&["eval", "/nonexistent/rules.fcl"], Some("x\n"));
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("cannot read"), "{}", stderr(&out));
    let broken = scratch("broken.fcl", "FUNCTION_BLOCK broken\nVAR_INPUT x : REAL;\n");
    let out = fcl(&["eval", broken.to_str().unwrap()], Some("x\n1\n"));
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("broken.fcl:"), "{}", stderr(&out));
    let out = fcl(
        &["eval", rules.to_str().unwrap(), "--block", "nope"],
        Some("x\n"),
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("no FUNCTION_BLOCK named `nope`"),
        "{}",
        stderr(&out)
    );
}

fn bench_number(report: &str, key: &str) -> f64 {
    report
        .lines()
        .find_map(|l| l.strip_prefix(key))
        .unwrap_or_else(|| panic!("no `{key}` in\n{report}"))
        .trim()
        .parse()
        .unwrap()
}

#[test]
fn bench_reports_ns_per_evaluation_and_evaluations_per_second() {
    let rules = scratch("room_bench.fcl", FCL);
    let out = fcl(
        &["bench", rules.to_str().unwrap(), "--seconds", "0.2"],
        None,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let report = stdout(&out);
    let ns = bench_number(&report, "ns per evaluation:");
    let per_second = bench_number(&report, "evaluations per second:");
    assert!(ns > 0.0 && per_second > 0.0, "{report}");
    // The two figures describe the same measurement.
    assert!((ns * per_second / 1e9 - 1.0).abs() < 0.01, "{report}");
    assert!(report.contains("random rows within RANGE"), "{report}");

    let table = scratch("bench.fld", "hum temp\n50 5\n10 20\n");
    let out = fcl(
        &[
            "bench",
            rules.to_str().unwrap(),
            "--input",
            table.to_str().unwrap(),
            "--seconds",
            "0.1",
            "--resolution",
            "100",
        ],
        None,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stdout(&out).contains("2 rows from"), "{}", stdout(&out));

    let bad = scratch("bench_bad.fld", "hum temp\n50\n");
    let out = fcl(
        &[
            "bench",
            rules.to_str().unwrap(),
            "--input",
            bad.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("bench_bad.fld:2:"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bench_passes_evaluates_a_fixed_count() {
    let rules = scratch("room_passes.fcl", FCL);
    let table = scratch("passes.fld", "hum temp\n50 5\n10 20\n30 25\n");
    let evaluations = |passes: &str| {
        let out = fcl(
            &[
                "bench",
                rules.to_str().unwrap(),
                "--input",
                table.to_str().unwrap(),
                "--passes",
                passes,
            ],
            None,
        );
        assert!(out.status.success(), "{}", stderr(&out));
        let report = stdout(&out);
        let line = report
            .lines()
            .find_map(|l| l.strip_prefix("evaluations: "))
            .unwrap_or_else(|| panic!("no evaluation count in\n{report}"));
        line.split_whitespace()
            .next()
            .unwrap()
            .parse::<u64>()
            .unwrap()
    };
    let one = evaluations("1");
    // One pass is whole passes over the 3 rows, at least 1024 evaluations.
    assert!(one >= 1024 && one % 3 == 0, "{one}");
    assert_eq!(evaluations("3"), 3 * one);
    // --passes replaces the timed measurement.
    let out = fcl(
        &[
            "bench",
            rules.to_str().unwrap(),
            "--passes",
            "1",
            "--seconds",
            "1",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
}

#[test]
fn bench_needs_a_range_for_random_rows() {
    let no_range = FCL.replacen("    RANGE := (0 .. 40);\n", "", 1);
    let rules = scratch("room_norange.fcl", &no_range);
    let out = fcl(
        &["bench", rules.to_str().unwrap(), "--seconds", "0.1"],
        None,
    );
    assert_eq!(out.status.code(), Some(1), "{}", stdout(&out));
    assert!(
        stderr(&out).contains("input `temp` has no finite RANGE"),
        "{}",
        stderr(&out)
    );
}
