//! `fcl export-fmu` from the outside: the FMUs it writes, stepped in fmpy, equal
//! `fcl eval` on fuzzylite's examples, and an invalid file is refused with its
//! diagnostics. Python is `$WMR_PYTHON`, else `<workspace>/.venv/bin/python`
//! (`bash scripts/setup.sh` makes it); a missing Python fails the test.

#[path = "../../test-support/python.rs"]
mod runner;

/// In a module of its own so that `scripts/test.sh` runs this slow suite as a
/// step of its own (`-- python::`) and skips it in the main run.
mod python {

    use std::path::{Path, PathBuf};
    use std::process::Command;

    fn fcl() -> &'static str {
        env!("CARGO_BIN_EXE_fcl")
    }

    /// A fresh scratch directory for one test.
    fn scratch(name: &str) -> PathBuf {
        let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("fcl-export-{name}"));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn run_python(script: &str, args: &[&std::ffi::OsStr]) -> String {
        super::runner::run_python(&["fmpy"], script, args)
    }

    #[test]
    fn fcl_export_fmu_on_the_fuzzylite_examples_equals_fcl_eval() {
        let examples = Path::new("/usr/share/doc/fuzzylite/examples");
        assert!(
            examples.is_dir(),
            "{} is missing: run `bash scripts/setup.sh` (Debian package fuzzylite)",
            examples.display()
        );
        let mut files = Vec::new();
        let mut stack = vec![examples.to_path_buf()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "fcl") {
                    files.push(p);
                }
            }
        }
        files.sort();
        assert_eq!(files.len(), 18, "expected the 18 Debian fuzzylite examples");
        let dir = scratch("fcl-export");
        let fcl = PathBuf::from(fcl());
        let mut args: Vec<&std::ffi::OsStr> = vec![fcl.as_os_str(), dir.as_os_str()];
        args.extend(files.iter().map(|p| p.as_os_str()));
        let text = run_python("fcl_export_vs_eval.py", &args);
        assert!(text.contains("18 passed, 0 failed"), "{text}");
    }

    #[test]
    fn fcl_export_fmu_refuses_invalid_fcl_with_diagnostics() {
        let dir = scratch("fcl-bad");
        let bad = dir.join("bad.fcl");
        std::fs::write(
        &bad,
        "FUNCTION_BLOCK x\nVAR_INPUT a : REAL; END_VAR\nFUZZIFY a TERM lo := (0,1) (1,0) END_FUZZIFY\nEND_FUNCTION_BLOCK\n",
    )
    .unwrap();
        let fmu = dir.join("bad.fmu");
        let out = Command::new(fcl())
            .arg("export-fmu")
            .arg(&bad)
            .arg("-o")
            .arg(&fmu)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{err}");
        assert!(
            err.contains("bad.fcl:3:"),
            "diagnostic with file:line:col expected: {err}"
        );
        assert!(!fmu.exists(), "no FMU may be written for invalid FCL");
    }
}

/// `fcl` copied alone into an empty folder still writes an FMU: the FMI
/// runtime library is embedded in it.
#[test]
fn a_lone_fcl_exports_an_fmu_with_the_embedded_library() {
    let base = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fcl-standalone");
    let _ = std::fs::remove_dir_all(&base);
    let (bin, work) = (base.join("bin"), base.join("work"));
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::create_dir_all(&work).unwrap();
    std::fs::copy(env!("CARGO_BIN_EXE_fcl"), bin.join("fcl")).unwrap();
    let rules = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../rules/navigation.fcl");
    std::fs::copy(rules, work.join("navigation.fcl")).unwrap();
    let out = std::process::Command::new(bin.join("fcl"))
        .args([
            "export-fmu",
            "navigation.fcl",
            "-o",
            "Nav.fmu",
            "--model-name",
            "Navigation",
        ])
        .current_dir(&work)
        .env_remove("WMR_FMU_LIB")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let listing = std::process::Command::new("unzip")
        .arg("-l")
        .arg(work.join("Nav.fmu"))
        .output()
        .expect("unzip is installed");
    let listing = String::from_utf8_lossy(&listing.stdout);
    assert!(
        listing.contains("binaries/linux64/Navigation.so"),
        "{listing}"
    );
    assert!(listing.contains("resources/navigation.fcl"), "{listing}");
}
