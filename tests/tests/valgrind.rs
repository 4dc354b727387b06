//! A short life of every FMU under valgrind memcheck: no invalid reads or writes, no
//! uninitialised jumps, no definite, indirect or possible leaks.

mod common;

/// In a module of its own so that `scripts/test.sh` runs this slow suite as a
/// step of its own (`-- valgrind::`) and skips it in the main run.
mod valgrind {

    use crate::common::*;
    use std::process::Command;

    /// `valgrind` running the host on `model`, with the memcheck flags of this suite.
    fn memcheck(model: &str, tag: &str, extra: &[&str]) -> (std::process::Output, String) {
        let valgrind = workspace::valgrind();
        let host = env!("CARGO_BIN_EXE_fmihost-run");
        let suppressions = workspace::workspace_root().join("tests/valgrind.supp");
        let unpacked = workspace::unpack_fresh(model, tag);
        let log = workspace::scratch_dir().join(format!("valgrind-{model}-{tag}.log"));
        let mut cmd = Command::new(&valgrind);
        cmd.args([
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect,possible",
            "--errors-for-leak-kinds=definite,indirect,possible",
            "--error-exitcode=97",
            "--keep-debuginfo=yes",
            "--num-callers=40",
        ])
        .arg(format!("--suppressions={}", suppressions.display()))
        .arg(format!("--log-file={}", log.display()))
        .arg(host)
        .args(extra)
        .arg(&unpacked.root)
        .arg("20");
        for (name, value) in user_start_values(model) {
            let text = match value {
                Value::Real(x) => format!("{x:?}"),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::String(s) => s,
            };
            cmd.arg(format!("{name}={text}"));
        }
        let out = cmd.output().expect("run valgrind");
        let report = std::fs::read_to_string(&log).unwrap_or_default();
        (out, report)
    }

    #[test]
    fn memcheck_as_invoked_here_does_catch_a_leak() {
        // Guards the test below against a memcheck set-up that could never fail.
        let (out, report) = memcheck("Kinematics", "selftest", &["--leak-for-selftest"]);
        assert_eq!(
            out.status.code(),
            Some(97),
            "memcheck missed a 4096-byte leak:\n{report}"
        );
        assert!(report.contains("definitely lost: 4,096 bytes"), "{report}");
    }

    #[test]
    fn every_fmu_runs_clean_under_valgrind_memcheck() {
        for model in MODELS {
            let (out, report) = memcheck(model, "valgrind", &[]);
            assert!(
                out.status.success(),
                "{model}: valgrind or the host failed ({}):\nstdout: {}\nstderr: {}\n{report}",
                out.status,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            let stdout = String::from_utf8_lossy(&out.stdout);
            assert!(
                stdout.contains("all checks passed"),
                "{model}: host output {stdout}"
            );
            // The host also ran fmi2SetReal(NaN) → fmi2Error, then fmi2Reset,
            // initialization and 100 steps, under memcheck.
            assert!(
                stdout.contains("= NaN) refused, then Reset, initialization and 100 steps"),
                "{model}: host output {stdout}"
            );
            assert!(
                report.contains("ERROR SUMMARY: 0 errors"),
                "{model}: memcheck found errors:\n{report}"
            );
        }
    }
}
