//! `wmr` on its own: a copy of the executable in an empty folder, run from
//! another empty folder, writes the six FMUs and `Robot.ssp`, each FMU carrying
//! the FMI runtime library that was embedded at build time.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh, empty scratch folder.
fn empty_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("standalone-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The binary of `wmr` copied alone into an empty folder of its own (one per
/// test: tests run in parallel).
fn lone_wmr(test: &str) -> PathBuf {
    let bin = empty_dir(&format!("{test}-bin")).join("wmr");
    std::fs::copy(env!("CARGO_BIN_EXE_wmr"), &bin).unwrap();
    bin
}

fn zip_entry(fmu: &Path, name: &str) -> Vec<u8> {
    let out = Command::new("unzip")
        .arg("-p")
        .arg(fmu)
        .arg(name)
        .output()
        .expect("unzip is installed");
    assert!(out.status.success(), "{} has no {name}", fmu.display());
    out.stdout
}

#[test]
fn a_lone_wmr_packs_six_fmus_with_the_embedded_library() {
    let wmr = lone_wmr("pack");
    let work = empty_dir("work");
    let out = Command::new(&wmr)
        .args(["pack", "--out", "d"])
        .current_dir(&work)
        .env_remove("WMR_FMU_LIB")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "wmr pack from an empty folder failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for model in [
        "Robot",
        "Formation",
        "Kinematics",
        "DistanceSensor",
        "PositionDirection",
        "FuzzyController",
    ] {
        let fmu = work.join("d").join(format!("{model}.fmu"));
        assert!(fmu.is_file(), "{} missing", fmu.display());
        let so = zip_entry(&fmu, &format!("binaries/linux64/{model}.so"));
        assert_eq!(&so[..4], b"\x7fELF", "{model}: the binary is an ELF file");
        assert!(
            so.windows(b"fmi2DoStep".len()).any(|w| w == b"fmi2DoStep"),
            "{model}: the binary exports the FMI functions"
        );
    }
    assert!(work.join("d/Robot.ssp").is_file());
}

#[test]
fn a_lone_wmr_exports_an_fcl_file_and_names_a_missing_override() {
    let wmr = lone_wmr("export");
    let work = empty_dir("export");
    let rules = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rules/navigation.fcl");
    std::fs::copy(rules, work.join("nav.fcl")).unwrap();
    let out = Command::new(&wmr)
        .args(["export-fmu", "nav.fcl", "-o", "Nav.fmu"])
        .current_dir(&work)
        .env_remove("WMR_FMU_LIB")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(work.join("Nav.fmu").is_file());

    // A run-time override that names no file is an error that says so.
    let out = Command::new(&wmr)
        .args(["pack", "--out", "d"])
        .current_dir(&work)
        .env("WMR_FMU_LIB", work.join("no-such-libfmu.so"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("WMR_FMU_LIB=") && err.contains("no-such-libfmu.so"),
        "{err}"
    );
}
