//! Shared helpers of the `fmt_*` tests: where the example files are, and model
//! comparison up to the canonical order.

#![allow(dead_code)]

use fuzzy_dsl::model::{FclFile, VarKind};
use std::path::{Path, PathBuf};

/// The workspace root.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The fuzzylite examples directory (Debian package `fuzzylite`).
pub fn fuzzylite_examples_dir() -> PathBuf {
    let dir = PathBuf::from("/usr/share/doc/fuzzylite/examples");
    assert!(
        dir.is_dir(),
        "{} is missing: install the Debian package fuzzylite (run `bash scripts/setup.sh`)",
        dir.display()
    );
    dir
}

/// Every `.fcl` file under `dir`, sorted.
pub fn fcl_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "fcl") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The 18 fuzzylite example `.fcl` files.
pub fn fuzzylite_examples() -> Vec<PathBuf> {
    fcl_files(&fuzzylite_examples_dir())
}

/// The external jFuzzyLogic corpus, where the build script found it
/// (`$FCL_CORPUS_DIR`, or `../shared/fcl-corpus/jfuzzylogic` next to the
/// workspace). Only tests compiled with `cfg(fcl_corpus)` run this.
pub fn jfuzzylogic_corpus() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("FCL_CORPUS_RESOLVED"));
    assert!(
        dir.is_dir(),
        "the jFuzzyLogic corpus is missing at {} (set FCL_CORPUS_DIR)",
        dir.display()
    );
    let files = fcl_files(&dir);
    assert!(!files.is_empty(), "no .fcl files in {}", dir.display());
    files
}

/// `file` with each block's variables stably sorted inputs, outputs, locals: the
/// order the canonical form writes them in.
pub fn sorted_by_kind(mut file: FclFile) -> FclFile {
    let rank = |k: VarKind| match k {
        VarKind::Input => 0,
        VarKind::Output => 1,
        VarKind::Local => 2,
    };
    for block in &mut file.blocks {
        block.variables.sort_by_key(|v| rank(v.kind));
    }
    file
}
