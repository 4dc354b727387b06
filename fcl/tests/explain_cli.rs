//! `fcl explain FILE`: the route the engine chose for each output, and why.

use std::process::Command;

#[test]
fn fcl_explain_names_the_navigation_routes() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../rules/navigation.fcl");
    let out = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(["explain", root])
        .output()
        .expect("runs fcl");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text,
        "v_left: closed-form PL under MAX (all terms piecewise linear)\n\
         v_right: closed-form PL under MAX (all terms piecewise linear)\n"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(["explain", "--resolution", "100", root])
        .output()
        .expect("runs fcl");
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("v_left: sampled at resolution 100 ("),
        "{text}"
    );
}

#[test]
fn fcl_explain_reports_a_broken_file() {
    let dir = std::env::temp_dir().join(format!("fcl-explain-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("broken.fcl");
    std::fs::write(&path, "FUNCTION_BLOCK b\nVAR_INPUT x : REAL;\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fcl"))
        .arg("explain")
        .arg(&path)
        .output()
        .expect("runs fcl");
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("error"));
    std::fs::remove_dir_all(&dir).ok();
}
