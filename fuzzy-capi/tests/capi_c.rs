//! The C API from C: `tests/c/capi_eval.c` is compiled with gcc against the
//! checked-in header and the crate's cdylib, evaluates `tests/c/ventilation.fcl`
//! through `fz_*` calls, and must print exactly what the Rust engine computes.
//!
//! `cargo test` builds the library with all its crate types, so the cdylib
//! `libfuzzy_dsl.so` sits next to this test executable in `target/<profile>/deps/`
//! and is always the one built from the same sources as the test. The program
//! is linked against that file by path, so the loader cannot pick another copy.

use fuzzy_dsl::Engine;
use std::path::{Path, PathBuf};
use std::process::Command;

const SETUP_HINT: &str = "run `bash scripts/setup.sh`";

fn crate_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The cdylib built for this test run.
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("deps dir").to_path_buf();
    let name = format!(
        "{}fuzzy_dsl{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    // Only `deps/`: `target/<profile>/` may hold an older copy uplifted by an
    // earlier `cargo build`.
    let lib = deps.join(&name);
    assert!(
        lib.is_file(),
        "no {name} in {}: the crate must build its cdylib for tests",
        deps.display()
    );
    lib
}

/// Compiles the C program once per test process; returns its path.
fn c_program() -> &'static Path {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| {
        let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi_c");
        std::fs::create_dir_all(&out_dir).unwrap();
        let exe = out_dir.join("capi_eval");
        let lib = cdylib();
        let status = Command::new("gcc")
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O1",
                "-g",
            ])
            .arg("-I")
            .arg(crate_dir().join("include"))
            .arg(crate_dir().join("tests/c/capi_eval.c"))
            .arg("-o")
            .arg(&exe)
            // Linking the library by its path records that path in the program
            // (the cdylib has no SONAME), so the loader takes exactly this file
            // and no search path, LD_LIBRARY_PATH included, can substitute a
            // stale copy.
            .arg(&lib)
            .arg("-lm")
            .status()
            .unwrap_or_else(|e| panic!("cannot run gcc ({e}); {SETUP_HINT}"));
        assert!(
            status.success(),
            "gcc failed to compile tests/c/capi_eval.c"
        );
        exe
    })
}

fn rules() -> PathBuf {
    crate_dir().join("tests/c/ventilation.fcl")
}

/// A grid over both inputs, past both ends of RANGE, in an order that makes
/// `window` (DEFAULT := NC) keep its value on some rows. Written once per test
/// process, so that one test never rewrites the file another one is reading.
fn table() -> (PathBuf, Vec<[f64; 2]>) {
    static TABLE: std::sync::OnceLock<(PathBuf, Vec<[f64; 2]>)> = std::sync::OnceLock::new();
    TABLE
        .get_or_init(|| {
            let mut rows = Vec::new();
            for i in 0..=24 {
                for j in 0..=12 {
                    rows.push([
                        -5.0 + 2.0 * i as f64,
                        -10.0 + 10.0 * j as f64 + 0.37 * i as f64,
                    ]);
                }
            }
            let mut text = String::from("humidity temperature\n");
            for r in &rows {
                text.push_str(&format!("{:?} {:?}\n", r[1], r[0]));
            }
            let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi_c/table.fld");
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, text).unwrap();
            (path, rows)
        })
        .clone()
}

/// What the Rust engine says for the same rows, in the same order.
fn rust_results(rows: &[[f64; 2]]) -> (Vec<String>, Vec<Vec<f64>>) {
    let src = std::fs::read_to_string(rules()).unwrap();
    let mut engine = Engine::from_fcl(&src).expect("ventilation.fcl compiles");
    let t = engine.input_index("temperature").unwrap();
    let h = engine.input_index("humidity").unwrap();
    let mut out = vec![0.0; engine.output_names().len()];
    let values = rows
        .iter()
        .map(|r| {
            let mut x = [0.0; 2];
            x[t] = r[0];
            x[h] = r[1];
            engine.evaluate(&x, &mut out);
            out.clone()
        })
        .collect();
    (engine.output_names().to_vec(), values)
}

fn parse_c_output(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let names = lines
        .next()
        .expect("header")
        .split(' ')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(' ')
                .map(|f| {
                    if f == "nan" {
                        f64::NAN
                    } else {
                        f.parse().unwrap()
                    }
                })
                .collect()
        })
        .collect();
    (names, rows)
}

#[test]
fn c_program_matches_the_rust_engine() {
    let (table, rows) = table();
    let out = Command::new(c_program())
        .arg(rules())
        .arg(&table)
        .output()
        .expect("run capi_eval");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "capi_eval failed ({}):\n{stderr}",
        out.status
    );
    let (names, values) = parse_c_output(&String::from_utf8(out.stdout).unwrap());
    let (want_names, want) = rust_results(&rows);
    assert_eq!(names, want_names);
    assert_eq!(values.len(), rows.len());
    let mut kept = 0;
    for (i, (got, want)) in values.iter().zip(&want).enumerate() {
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            // %.17g reads back to the same double.
            assert!(
                g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()),
                "row {i} {}: C {g} vs Rust {w}",
                names[k]
            );
        }
        if i > 0 && got[1] == values[i - 1][1] {
            kept += 1;
        }
    }
    // The table exercises NC (rows where `window` keeps its value) and firing rows.
    assert!(kept > 0 && kept < rows.len() - 1, "NC rows: {kept}");
}

#[test]
fn c_program_is_clean_under_valgrind() {
    let (table, _) = table();
    let out = Command::new("valgrind")
        .args([
            "--quiet",
            "--error-exitcode=99",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
        ])
        .arg(c_program())
        .arg(rules())
        .arg(&table)
        .output()
        .unwrap_or_else(|e| panic!("cannot run valgrind ({e}); {SETUP_HINT}"));
    assert!(
        out.status.success(),
        "valgrind reports errors or leaks ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}
