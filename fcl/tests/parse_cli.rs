//! `fcl check` and `fcl dump --json` as a user runs them.

use std::path::PathBuf;
use std::process::Command;

fn fcl() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fcl"))
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fcl-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

const GOOD: &str = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1); TERM unused := 5; END_FUZZIFY
DEFUZZIFY y TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1);
  METHOD : COG; DEFAULT := 0; RANGE := (0 .. 10); END_DEFUZZIFY
RULEBLOCK r AND : MIN; ACT : MIN; ACCU : MAX;
  RULE 1 : IF x IS lo THEN y IS lo;
  RULE 2 : IF x IS hi THEN y IS hi;
END_RULEBLOCK
END_FUNCTION_BLOCK
";

#[test]
fn check_passes_valid_files_and_shows_warnings() {
    let p = temp("good.fcl", GOOD);
    let out = fcl().arg("check").arg(&p).output().expect("run fcl");
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(":4:65: warning: term `unused` of `x` is never used"),
        "{err}"
    );
}

#[test]
fn check_fails_on_any_error_and_reports_every_file() {
    let good = temp("ok.fcl", GOOD);
    let bad = temp("bad.fcl", &GOOD.replace("IS hi THEN", "IS high THEN"));
    let out = fcl()
        .arg("check")
        .arg(&bad)
        .arg(&good)
        .output()
        .expect("run fcl");
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.fcl:9:20: error: undefined term `high` of `x`; did you mean `hi`?\n"),
        "{err}"
    );
    assert!(
        err.contains("9 |   RULE 2 : IF x IS high THEN y IS hi;"),
        "{err}"
    );
    assert!(err.contains("\n  |                    ^^^^\n"), "{err}");
    assert!(err.contains("ok.fcl:4:65: warning"), "{err}");
}

#[test]
fn check_reports_an_unreadable_file() {
    let out = fcl()
        .args(["check", "/nonexistent/x.fcl"])
        .output()
        .expect("run fcl");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read file"));
}

#[test]
fn dump_prints_the_model_as_json() {
    let p = temp("dump.fcl", GOOD);
    let out = fcl()
        .args(["dump", "--json"])
        .arg(&p)
        .output()
        .expect("run fcl");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let fb = &v["blocks"][0];
    assert_eq!(fb["name"], "t");
    assert_eq!(fb["variables"][0]["name"], "x");
    assert_eq!(fb["variables"][0]["kind"], "Input");
    assert_eq!(fb["rule_blocks"][0]["rules"][1]["label"], "2");
    assert_eq!(fb["variables"][1]["defuzzify"]["method"], "Cog");
    let bad = temp("dumpbad.fcl", "FUNCTION_BLOCK");
    let out = fcl()
        .args(["dump", "--json"])
        .arg(&bad)
        .output()
        .expect("run fcl");
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
}

/// JSON has no NaN: the dump writes `DEFAULT := nan` as the string "nan" (serde_json
/// alone writes `null`), and the JSON reads back into the same model.
#[test]
fn dump_keeps_a_nan_default() {
    let src = GOOD.replace("DEFAULT := 0;", "DEFAULT := nan;");
    let p = temp("dumpnan.fcl", &src);
    let out = fcl()
        .args(["dump", "--json"])
        .arg(&p)
        .output()
        .expect("run fcl");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let fb = &v["blocks"][0];
    let default = &fb["variables"][1]["defuzzify"]["default"];
    assert_eq!(default["value"], "nan", "{default}");
    assert_eq!(default["explicit"], true);
    // A finite default stays a number, and the model reads back unchanged.
    let file = fuzzy_dsl::parse::parse(&src).expect("parses");
    let back: fuzzy_dsl::FclFile =
        serde_json::from_slice(&out.stdout).expect("the dump reads back");
    assert_eq!(back, file);
    let p = temp("dumpzero.fcl", GOOD);
    let out = fcl()
        .args(["dump", "--json"])
        .arg(&p)
        .output()
        .expect("run fcl");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(
        v["blocks"][0]["variables"][1]["defuzzify"]["default"]["value"],
        0.0
    );
}
