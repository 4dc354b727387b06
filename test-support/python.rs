//! The Python runner that the Python test suites of `fcl` and `wmr` share
//! (`fcl/tests/export_fmu.rs`, `wmr/tests/fmu_python.rs`). It is not a crate:
//! each test file includes it with `#[path = "../../test-support/python.rs"] mod runner;`.
//!
//! Python is `$WMR_PYTHON`, else `<workspace>/.venv/bin/python`
//! (`bash scripts/setup.sh` makes it). A Python that cannot import the packages
//! a suite needs fails the test; it does not skip it.

use std::ffi::OsStr;
use std::path::PathBuf;
use std::process::Command;

/// The workspace root: the parent of the including crate's folder.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// The Python to run, after checking that it imports every module of `modules`.
pub fn python(modules: &[&str]) -> PathBuf {
    let py = std::env::var_os("WMR_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join(".venv/bin/python"));
    let imports = format!("import {}", modules.join(", "));
    let ok = Command::new(&py)
        .args(["-c", &imports])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok,
        "{} cannot import {}: run `bash scripts/setup.sh` (or set WMR_PYTHON)",
        py.display(),
        modules.join(" and ")
    );
    py
}

/// Runs `tests/python/<script>` with `args` in a Python that imports `modules`,
/// prints its output and returns it (stdout, then stderr); fails the test when
/// the script fails.
pub fn run_python(modules: &[&str], script: &str, args: &[&OsStr]) -> String {
    let out = Command::new(python(modules))
        .arg(root().join("tests/python").join(script))
        .args(args)
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{text}");
    assert!(out.status.success(), "{script} failed:\n{text}");
    text
}
