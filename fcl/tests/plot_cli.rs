//! `fcl plot` and `fcl surface` end to end.

use std::path::PathBuf;
use std::process::Command;

const FCL: &str = "FUNCTION_BLOCK t
VAR_INPUT a : REAL; b : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY a RANGE := (0 .. 10); TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1); END_FUZZIFY
FUZZIFY b RANGE := (-1 .. 1); TERM neg := (-1, 1) (1, 0); TERM pos := (-1, 0) (1, 1); END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 100); TERM small := (0, 1) (50, 0); TERM big := (50, 0) (100, 1);
  METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r AND : MIN; OR : MAX; ACT : MIN; ACCU : MAX;
  RULE 1 : IF a IS lo AND b IS neg THEN y IS small;
  RULE 2 : IF a IS hi OR b IS pos THEN y IS big;
END_RULEBLOCK
END_FUNCTION_BLOCK
";

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fcl-plot-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("t.fcl"), FCL).unwrap();
    dir
}

#[test]
fn plot_writes_one_svg_per_variable() {
    let dir = scratch("plot");
    let out = dir.join("svg");
    let st = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .arg("plot")
        .arg(dir.join("t.fcl"))
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    for v in ["a", "b", "y"] {
        let svg = std::fs::read_to_string(out.join(format!("{v}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{v}");
        assert_eq!(svg.matches("<path").count(), 2, "{v}: one curve per term");
    }
    // The curve of `a is lo` starts at μ = 1 (top of the frame) and ends at 0.
    let a = std::fs::read_to_string(out.join("a.svg")).unwrap();
    assert!(a.contains(">lo</text>") && a.contains(">hi</text>"));
}

#[test]
fn surface_writes_a_heat_map_and_rejects_unknown_names() {
    let dir = scratch("surface");
    let svg = dir.join("s.svg");
    let ok = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(["surface"])
        .arg(dir.join("t.fcl"))
        .args([
            "--x", "a", "--y", "b", "--output", "y", "--grid", "10", "-o",
        ])
        .arg(&svg)
        .status()
        .unwrap();
    assert!(ok.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    // 10 × 10 cells plus 50 colour-bar rectangles, frame and background.
    assert!(text.matches("<rect").count() >= 150, "{}", text.len());
    let bad = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(["surface"])
        .arg(dir.join("t.fcl"))
        .args(["--x", "a", "--y", "nope", "--output", "y", "-o"])
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("`nope` is not an input"), "{err}");
    let bad_set = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(["surface"])
        .arg(dir.join("t.fcl"))
        .args([
            "--x", "a", "--y", "b", "--output", "y", "--set", "a=x", "-o",
        ])
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(bad_set.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad_set.stderr).contains("is not a number"));
}
