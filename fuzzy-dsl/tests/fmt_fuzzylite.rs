//! `fcl fmt --dialect fuzzylite`: the `fuzzylite` CLI imports our output with the
//! meaning of the original. For each of the 18 Debian examples, fuzzylite itself
//! evaluates the original file and our fuzzylite-dialect rewrite on the input rows
//! of the example's shipped `.fld` file, and the two tables must agree. For the
//! jFuzzyLogic-dialect corpora (the project's own, and the external one when it
//! is present) fuzzylite on our rewrite must agree with our engine.

mod fmt_common;
mod own_corpus;

use fmt_common::fuzzylite_examples;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A scratch directory for one test of this process.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fcl-fmt-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the fuzzylite CLI and returns its stdout; fails on any sign of an import
/// error (the CLI exits 0 even then, so stderr and the output are checked too).
fn fuzzylite(args: &[&str]) -> String {
    let out = Command::new("fuzzylite")
        .args(args)
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot run the `fuzzylite` CLI ({e}); run `bash scripts/setup.sh`")
        });
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stderr.trim().is_empty() && !stdout.contains("error]"),
        "fuzzylite {args:?} failed:\n{stdout}\n{stderr}"
    );
    stdout
}

/// Our fuzzylite-dialect rewrite of `path`, as `fcl fmt --dialect fuzzylite`
/// makes it: the validated model written with the source's comments.
fn rewrite(path: &Path) -> String {
    let src = std::fs::read_to_string(path).unwrap();
    let render = |d: &[fuzzy_dsl::Diagnostic]| {
        fuzzy_dsl::diag::render_all(d, &src, &path.display().to_string())
    };
    let (file, _) = fuzzy_dsl::load(&src).unwrap_or_else(|d| panic!("{}", render(&d)));
    fuzzy_dsl::format::format(&file, Some(&src), fuzzy_dsl::format::Dialect::Fuzzylite)
        .unwrap_or_else(|d| {
            panic!(
                "fcl fmt --dialect fuzzylite {}:\n{}",
                path.display(),
                render(&d)
            )
        })
}

/// A whitespace-separated table with a header line.
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn table(text: &str) -> Table {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = lines
        .next()
        .expect("a header line")
        .split_whitespace()
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| {
            l.split_whitespace()
                .map(|v| {
                    v.parse::<f64>()
                        .unwrap_or_else(|_| panic!("bad value `{v}` in `{l}`"))
                })
                .collect()
        })
        .collect();
    Table { header, rows }
}

/// The input columns of the example's shipped `.fld` file, as an `.fld` input file.
fn input_rows(example: &Path, inputs: usize, stem: &Path) -> PathBuf {
    let shipped = std::fs::read_to_string(example.with_extension("fld")).unwrap();
    let text: String = shipped
        .lines()
        .map(|l| {
            l.split_whitespace()
                .take(inputs)
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect();
    let path = stem.with_extension("inputs.fld");
    std::fs::write(&path, text).unwrap();
    path
}

fn evaluate(fcl: &Path, inputs: &Path) -> Table {
    let fcl = fcl.to_str().unwrap();
    let inputs = inputs.to_str().unwrap();
    table(&fuzzylite(&[
        "-i",
        fcl,
        "-if",
        "fcl",
        "-of",
        "fld",
        "-d",
        inputs,
        "-decimals",
        "17",
        "-dheader",
        "true",
        "-dinputs",
        "true",
    ]))
}

#[test]
fn fuzzylite_evaluates_our_rewrite_of_every_example_like_the_original() {
    let dir = scratch("examples");
    let examples = fuzzylite_examples();
    assert_eq!(examples.len(), 18);
    let mut worst = 0.0_f64;
    for (i, example) in examples.iter().enumerate() {
        let src = std::fs::read_to_string(example).unwrap();
        let model = fuzzy_dsl::parse::parse(&src).expect("the example parses");
        let block = &model.blocks[0];
        let inputs = block.inputs().count();

        let stem = format!("{i}-{}", example.file_stem().unwrap().to_string_lossy());
        let ours = dir.join(format!("{stem}.ours.fcl"));
        std::fs::write(&ours, rewrite(example)).unwrap();
        let rows = input_rows(example, inputs, &dir.join(stem));
        let expected = evaluate(example, &rows);
        let actual = evaluate(&ours, &rows);

        let name = example.display();
        assert_eq!(expected.header, actual.header, "{name}: columns differ");
        assert_eq!(
            expected.rows.len(),
            1024,
            "{name}: fuzzylite evaluated too few rows"
        );
        assert_eq!(
            expected.rows.len(),
            actual.rows.len(),
            "{name}: row count differs"
        );
        for (i, (e, a)) in expected.rows.iter().zip(&actual.rows).enumerate() {
            for (col, (x, y)) in e.iter().zip(a).enumerate() {
                let same = (x.is_nan() && y.is_nan()) || x == y;
                if !same {
                    worst = worst.max((x - y).abs());
                }
                assert!(
                    same || (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                    "{name}: row {i} column {}: original {x}, rewrite {y}",
                    expected.header[col]
                );
            }
        }
    }
    eprintln!("largest difference between original and rewrite: {worst:e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Formats `src` for fuzzylite, or returns the error messages.
fn to_fuzzylite(src: &str) -> Result<String, Vec<String>> {
    let file = fuzzy_dsl::parse::parse(src).expect("test input parses");
    fuzzy_dsl::format::format_fuzzylite(&file, Some(src))
        .map_err(|d| d.into_iter().map(|d| d.message).collect())
}

const HEADER: &str = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; y : REAL; END_VAR
VAR_OUTPUT z : REAL; w : REAL; END_VAR
FUZZIFY x RANGE := (0 .. 1); TERM a := TRIAN 0 0 1; TERM b := TRIAN 0 1 1; END_FUZZIFY
FUZZIFY y RANGE := (0 .. 1); TERM a := TRIAN 0 0 1; TERM b := TRIAN 0 1 1; END_FUZZIFY
DEFUZZIFY z RANGE := (0 .. 1); TERM a := TRIAN 0 0 1; TERM b := TRIAN 0 1 1;
  METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
DEFUZZIFY w RANGE := (0 .. 1); TERM a := TRIAN 0 0 1; TERM b := TRIAN 0 1 1;
  METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
";

fn with_rules(settings: &str, rules: &str) -> String {
    format!("{HEADER}RULEBLOCK r\n{settings}\n{rules}\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n")
}

/// The `RULE` lines of a fuzzylite rewrite.
fn rule_lines(text: &str) -> Vec<String> {
    text.lines()
        .map(str::trim)
        .filter(|l| l.starts_with("RULE "))
        .map(String::from)
        .collect()
}

#[test]
fn an_output_without_range_gets_the_universe_of_its_terms() {
    let src = "FUNCTION_BLOCK t VAR_INPUT x : REAL; END_VAR VAR_OUTPUT y : REAL; END_VAR
        FUZZIFY x TERM a := TRIAN 0 0 1; END_FUZZIFY
        DEFUZZIFY y TERM a := TRIAN -2 0 1; TERM b := GAUSS 3 0.5; METHOD : COG; END_DEFUZZIFY
        RULEBLOCK r ACT : MIN; ACCU : MAX; RULE 1 : IF x IS a THEN y IS b; END_RULEBLOCK
        END_FUNCTION_BLOCK";
    let out = to_fuzzylite(src).unwrap();
    assert!(out.contains("  RANGE := (-2 .. 5);\n"), "{out}");
}

#[test]
fn rule_block_accu_moves_into_each_output() {
    let src = with_rules(
        "AND : MIN; OR : MAX; ACT : MIN; ACCU : BSUM;",
        "RULE 1 : IF x IS a THEN z IS a, w IS b;",
    );
    let out = to_fuzzylite(&src).unwrap();
    assert_eq!(out.matches("ACCU : BSUM;").count(), 2, "{out}");
    let rules_section = &out[out.find("RULEBLOCK").unwrap()..];
    assert!(!rules_section.contains("ACCU"), "{out}");
    assert_eq!(
        rule_lines(&out),
        ["RULE 1 : if x is a then z is a and w is b"]
    );
}

#[test]
fn negated_compound_antecedents_use_de_morgan() {
    let src = with_rules(
        "AND : MIN; OR : MAX; ACT : MIN; ACCU : MAX;",
        "RULE 1 : IF NOT (x IS a AND y IS NOT b) THEN z IS a;
         RULE 2 : IF NOT (NOT x IS a) OR y IS b THEN z IS b;
         RULE 3 : IF NOT (x IS a OR (y IS b AND x IS b)) THEN w IS a;",
    );
    let out = to_fuzzylite(&src).unwrap();
    assert_eq!(
        rule_lines(&out),
        [
            "RULE 1 : if x is not a or y is not not b then z is a",
            "RULE 2 : if x is not not a or y is b then z is b",
            "RULE 3 : if x is not a and (y is not b or x is not b) then w is a",
        ]
    );
    // Without a dual AND/OR pair the rewrite would change the meaning.
    let src = with_rules(
        "AND : PROD; OR : MAX; ACT : MIN; ACCU : MAX;",
        "RULE 1 : IF NOT (x IS a AND y IS b) THEN z IS a;",
    );
    let errors = to_fuzzylite(&src).unwrap_err();
    assert!(errors.iter().any(|e| e.contains("De Morgan")), "{errors:?}");
}

#[test]
fn conclusion_weights_become_rule_weights() {
    let src = with_rules(
        "AND : MIN; OR : MAX; ACT : MIN; ACCU : MAX;",
        "RULE 1 : IF x IS a THEN z IS a WITH 0.5, w IS b WITH 0.25;
         RULE 2 : IF x IS b THEN z IS b, w IS a WITH 0.75;
         RULE 3 : IF y IS b THEN z IS a WITH 0.5, w IS a WITH 0.5;",
    );
    let out = to_fuzzylite(&src).unwrap();
    assert_eq!(
        rule_lines(&out),
        [
            "RULE 1 : if x is a then z is a with 0.5",
            "RULE 1 : if x is a then w is b with 0.25",
            "RULE 2 : if x is b then z is b and w is a with 0.75",
            "RULE 3 : if y is b then z is a and w is a with 0.5",
        ]
    );
}

#[test]
fn constructs_without_a_fuzzylite_equivalent_are_errors() {
    let cases = [
        (
            "FUNCTION_BLOCK t VAR_INPUT x : REAL; END_VAR VAR v : REAL; END_VAR
             FUZZIFY x TERM a := TRIAN 0 0 1; END_FUZZIFY END_FUNCTION_BLOCK",
            "no local variables",
        ),
        (
            "FUNCTION_BLOCK t VAR_INPUT x : REAL; END_VAR
             FUZZIFY x TERM a := 0.5; END_FUZZIFY END_FUNCTION_BLOCK",
            "no singleton term",
        ),
        (
            "FUNCTION_BLOCK t VAR_OUTPUT y : REAL; END_VAR
             DEFUZZIFY y RANGE := (0 .. 1); TERM a := SINGLETONS (0, 1) (1, 0.5);
             METHOD : COGS; END_DEFUZZIFY END_FUNCTION_BLOCK",
            "weighted singletons",
        ),
        (
            "FUNCTION_BLOCK t VAR_OUTPUT y : REAL; END_VAR
             DEFUZZIFY y TERM a := Ramp 0 1; METHOD : COG; ACCU : MAX; END_DEFUZZIFY
             END_FUNCTION_BLOCK",
            "needs a RANGE",
        ),
        (
            "FUNCTION_BLOCK a END_FUNCTION_BLOCK FUNCTION_BLOCK b END_FUNCTION_BLOCK",
            "only the first FUNCTION_BLOCK",
        ),
        (
            "FUNCTION_BLOCK t OPTION x END_OPTION END_FUNCTION_BLOCK",
            "no OPTION blocks",
        ),
    ];
    for (src, expected) in cases {
        let errors = to_fuzzylite(src).unwrap_err();
        assert!(
            errors.iter().any(|e| e.contains(expected)),
            "expected an error containing {expected:?} for\n{src}\ngot {errors:?}"
        );
    }
    let hedged = with_rules("", "RULE 1 : IF x IS a THEN z IS very a WITH 0.5, w IS b;");
    let errors = to_fuzzylite(&hedged).unwrap_err();
    assert!(
        errors.iter().any(|e| e.contains("conclusions have hedges")),
        "{errors:?}"
    );
}

#[test]
fn defaults_are_written_out_as_the_engine_applies_them() {
    let src = with_rules(
        "",
        "RULE 1 : IF x IS a AND NOT (y IS b OR x IS b) THEN z IS a;
         RULE 2 : IF y IS a THEN w IS b;",
    );
    let out = to_fuzzylite(&src).unwrap();
    let block = &out[out.find("RULEBLOCK").unwrap()..];
    for line in ["  AND : MIN;", "  OR : MAX;", "  ACT : MIN;"] {
        assert!(
            block.lines().any(|l| l == line),
            "missing `{line}` in\n{out}"
        );
    }
    assert_eq!(out.matches("  ACCU : MAX;\n").count(), 2, "{out}");
    assert_eq!(out.matches("  METHOD : COG;\n").count(), 2, "{out}");
    assert_eq!(
        rule_lines(&out)[0],
        "RULE 1 : if x is a and (y is not b and x is not b) then z is a"
    );

    // An output whose terms are all Sugeno terms is a weighted average.
    let src = "FUNCTION_BLOCK t VAR_INPUT x : REAL; END_VAR VAR_OUTPUT y : REAL; END_VAR
        FUZZIFY x TERM a := TRIAN 0 0 1; END_FUZZIFY
        DEFUZZIFY y TERM k := 2; TERM l := Linear 1 0; END_DEFUZZIFY
        RULEBLOCK r RULE 1 : IF x IS a THEN y IS k; END_RULEBLOCK END_FUNCTION_BLOCK";
    let out = to_fuzzylite(src).unwrap();
    assert!(out.contains("  METHOD : COGS;\n"), "{out}");
    assert!(!out.contains("ACCU") && !out.contains("ACT"), "{out}");

    // The ACCU of the first rule block that concludes an output wins.
    let src = with_rules(
        "ACCU : BSUM;",
        "RULE 1 : IF x IS a THEN z IS a;
         END_RULEBLOCK RULEBLOCK s ACCU : NSUM;
         RULE 1 : IF x IS a THEN z IS b, w IS a;",
    );
    let out = to_fuzzylite(&src).unwrap();
    let z = &out[out.find("DEFUZZIFY z").unwrap()..out.find("DEFUZZIFY w").unwrap()];
    let w = &out[out.find("DEFUZZIFY w").unwrap()..out.find("RULEBLOCK").unwrap()];
    assert!(
        z.contains("ACCU : BSUM;") && w.contains("ACCU : NSUM;"),
        "{out}"
    );
}

#[test]
fn jfuzzylogic_shapes_and_functions_are_written_as_fuzzylite_reads_them() {
    let src = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x
  RANGE := (-1 .. 1);
  TERM g := GBELL 2 4 0.5;      (* width slope centre *)
  TERM s := SIGM 8 0.25;
  TERM c := COSINE 0.5 0;
  TERM p := (0, 0) (0.5, 1) (1, 0);
END_FUZZIFY
DEFUZZIFY y
  RANGE := (-10 .. 10);
  TERM f := FUNCTION -x * 2 + LOG(x) - 1e-3;
  TERM k := 3;
  METHOD : COGS;
END_DEFUZZIFY
RULEBLOCK r
  AND : MIN;
  OR : MAX;
  RULE 1 : IF x IS g THEN y IS f;
  RULE 2 : IF x IS very s OR x IS c THEN y IS k;
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let out = to_fuzzylite(src).unwrap();
    for line in [
        "TERM g := Bell 0.5 2 4; // width slope centre",
        "TERM s := Sigmoid 0.25 8;",
        "TERM c := Cosine 0 1;",
        "TERM p := (0, 0) (0.5, 1) (1, 0);",
        "TERM f := Function (((0-x)*2)+log10(x))-0.001;",
        "TERM k := 3;",
        "METHOD : COGS;",
        "DEFAULT := nan;",
        "RULE 2 : if x is very s or x is c then y is k",
    ] {
        assert!(
            out.lines().any(|l| l.trim() == line),
            "missing `{line}` in\n{out}"
        );
    }
    // And fuzzylite reads it: its own FLL export lists the terms we wrote.
    let dir = scratch("shapes");
    let path = dir.join("shapes.fcl");
    std::fs::write(&path, &out).unwrap();
    let fll = fuzzylite(&["-i", path.to_str().unwrap(), "-of", "fll", "-decimals", "3"]);
    for term in [
        "term: g Bell 0.500 2.000 4.000",
        "term: s Sigmoid 0.250 8.000",
        "term: c Cosine 0.000 1.000",
        "term: p Discrete 0.000 0.000 0.500 1.000 1.000 0.000",
        "term: f Function (((0-x)*2)+log10(x))-0.001",
        "term: k Constant 3.000",
        "rule: if x is very s or x is c then y is k",
    ] {
        assert!(
            fll.contains(term),
            "fuzzylite did not read `{term}`:\n{fll}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn jfuzzylogic_sum_accumulation_is_fuzzylites_unbounded_sum() {
    let src = with_rules("ACCU : SUM;", "RULE 1 : IF x IS a THEN z IS a, w IS b;");
    let out = to_fuzzylite(&src).unwrap();
    assert_eq!(out.matches("  ACCU : UnboundedSum;\n").count(), 2, "{out}");
    let dir = scratch("sum");
    let path = dir.join("sum.fcl");
    std::fs::write(&path, &out).unwrap();
    let fll = fuzzylite(&["-i", path.to_str().unwrap(), "-of", "fll"]);
    assert_eq!(fll.matches("aggregation: UnboundedSum").count(), 2, "{fll}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A small seeded generator for input rows (SplitMix64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// For jFuzzyLogic files there is no fuzzylite original to compare with, so the
/// reference is our engine in fuzzylite's sampling mode (resolution 100) on the
/// original file: fuzzylite must compute the same on our rewrite. This checks
/// that the defaults the rewrite spells out, the RANGE it adds and the mapped
/// shapes mean what the engine reads in the original. Returns the files compared
/// (those that load, have a fuzzylite rewrite and build an engine).
fn compare_rewrites_with_our_engine(test: &str, files: &[PathBuf]) -> Vec<PathBuf> {
    use fuzzy_dsl::engine::{Engine, EngineOptions};
    let dir = scratch(test);
    let options = EngineOptions {
        resolution: Some(100),
        ..EngineOptions::default()
    };
    let mut compared = Vec::new();
    let mut worst = 0.0_f64;
    for (i, path) in files.iter().enumerate() {
        let src = std::fs::read_to_string(path).unwrap();
        let Ok((file, _)) = fuzzy_dsl::load(&src) else {
            continue;
        };
        let Ok(rewrite) = fuzzy_dsl::format::format_fuzzylite(&file, Some(&src)) else {
            continue;
        };
        let Ok(mut engine) = Engine::from_fcl_with(&src, &options) else {
            continue;
        };
        let block = &file.blocks[0];
        let inputs: Vec<_> = block.inputs().collect();
        let outputs: Vec<_> = block.outputs().collect();

        let mut rng = Rng(0x5EED ^ i as u64);
        let mut table = inputs
            .iter()
            .map(|v| v.name.as_str())
            .collect::<Vec<_>>()
            .join(" ");
        table.push('\n');
        let mut rows = Vec::new();
        for _ in 0..200 {
            let row: Vec<f64> = inputs
                .iter()
                .map(|v| {
                    let (lo, hi) = v
                        .range
                        .or_else(|| fuzzy_dsl::validate::universe(v))
                        .unwrap_or((0.0, 1.0));
                    lo + (hi - lo) * rng.next()
                })
                .collect();
            let line: Vec<String> = row.iter().map(ToString::to_string).collect();
            table.push_str(&line.join(" "));
            table.push('\n');
            rows.push(row);
        }
        let ours = dir.join(format!("{i}.fcl"));
        let data = dir.join(format!("{i}.fld"));
        std::fs::write(&ours, &rewrite).unwrap();
        std::fs::write(&data, &table).unwrap();
        let result = evaluate(&ours, &data);

        let name = path.display();
        assert_eq!(
            result.rows.len(),
            rows.len(),
            "{name}: fuzzylite evaluated too few rows"
        );
        let mut out = vec![0.0; outputs.len()];
        for (r, row) in rows.iter().enumerate() {
            engine.evaluate(row, &mut out);
            for (k, v) in outputs.iter().enumerate() {
                let ours = out[k];
                let theirs = result.rows[r][inputs.len() + k];
                let width = v
                    .range
                    .or_else(|| fuzzy_dsl::validate::universe(v))
                    .map_or(1.0, |(lo, hi)| (hi - lo).abs().max(1e-300));
                let diff = if ours.is_nan() && theirs.is_nan() {
                    0.0
                } else {
                    (ours - theirs).abs() / width
                };
                worst = worst.max(if diff.is_nan() { f64::INFINITY } else { diff });
                assert!(
                    diff <= 1e-9,
                    "{name}: row {r} ({row:?}) output {}: engine {ours}, fuzzylite on the rewrite {theirs}\n{rewrite}",
                    v.name
                );
            }
        }
        compared.push(path.clone());
    }
    eprintln!(
        "compared {} files; largest difference {worst:e} of range",
        compared.len()
    );
    std::fs::remove_dir_all(&dir).ok();
    compared
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn fuzzylite_evaluates_our_rewrite_of_the_jfuzzylogic_corpus_like_our_engine() {
    let compared = compare_rewrites_with_our_engine("corpus", &fmt_common::jfuzzylogic_corpus());
    assert!(
        compared.len() >= 20,
        "only {} corpus files could be compared",
        compared.len()
    );
}

/// The same over the project's own corpus, where the set of files that can be
/// compared is known exactly.
#[test]
fn fuzzylite_evaluates_our_rewrite_of_the_own_corpus_like_our_engine() {
    let compared = compare_rewrites_with_our_engine("own-corpus", &own_corpus::accepted_paths());
    let names: Vec<String> = compared
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, OWN_CORPUS_COMPARED);
}

/// The accepted own-corpus files that fuzzylite can evaluate. The others use what
/// it has no equivalent for, and `fcl fmt --dialect fuzzylite` says so:
/// `ferry_rudder.fcl` (NOT around OR with AND : PROD and no OR set),
/// `orchard_two_blocks.fcl` (two function blocks), `parcel_sorter.fcl`
/// (SINGLETONS), `shape_gallery.fcl` (a singleton input term) and
/// `standby_no_rules.fcl` (an output without terms or RANGE).
const OWN_CORPUS_COMPARED: &[&str] = &[
    "aquarium_heater.fcl",
    "battery_charger.fcl",
    "bike_gears_crlf.fcl",
    "espresso_sugeno.fcl",
    "greenhouse_misting.fcl",
    "kiln_lowercase.fcl",
    "pond_pump.fcl",
    "ski_lift_norms.fcl",
    "solar_tracker_range.fcl",
];
