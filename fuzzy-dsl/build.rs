//! Finds the external jFuzzyLogic corpus for the tests that need it.
//!
//! The directory is `$FCL_CORPUS_DIR`, or `../shared/fcl-corpus/jfuzzylogic` next to
//! the workspace root. When it exists the tests are compiled with `cfg(fcl_corpus)`;
//! otherwise they are compiled as ignored, with a reason, and cargo prints one
//! warning. Either way `FCL_CORPUS_RESOLVED` holds the absolute path.

use std::path::{Path, PathBuf};

/// How many tests are ignored without the corpus (checked by `corpus_skip_count`
/// in `tests/parse_own_corpus.rs`).
const SKIPPED_WITHOUT_CORPUS: usize = 10;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(fcl_corpus)");
    println!("cargo::rerun-if-env-changed=FCL_CORPUS_DIR");
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rustc-env=FCL_CORPUS_SKIPPED={SKIPPED_WITHOUT_CORPUS}");

    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let dir = match std::env::var_os("FCL_CORPUS_DIR").filter(|v| !v.is_empty()) {
        Some(v) => manifest.join(v),
        None => manifest.join("../../shared/fcl-corpus/jfuzzylogic"),
    };
    let dir = normalize(&dir);
    println!("cargo::rustc-env=FCL_CORPUS_RESOLVED={}", dir.display());

    if dir.is_dir() {
        println!("cargo::rustc-cfg=fcl_corpus");
        println!("cargo::rerun-if-changed={}", dir.display());
        return;
    }
    // Cargo scans a watched directory recursively, so an ancestor that holds this
    // workspace (and so its `target/`) would make every build rerun this script;
    // such an ancestor is not watched, and setting FCL_CORPUS_DIR reruns it.
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("set by cargo"));
    if let Some(ancestor) = dir.ancestors().find(|a| a.is_dir()) {
        if !manifest.starts_with(ancestor) && !out_dir.starts_with(ancestor) {
            println!("cargo::rerun-if-changed={}", ancestor.display());
        }
    }
    println!(
        "cargo::warning=the external jFuzzyLogic corpus was not found at {}: \
         {SKIPPED_WITHOUT_CORPUS} tests are skipped (set FCL_CORPUS_DIR to its directory)",
        dir.display()
    );
}

/// `path` without `.` and `..` components (the directory need not exist).
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}
