//! The FMUs of `wmr pack` in real masters: fmpy 0.3.32 and fmutool
//! (fmu-manipulation-toolbox 2.0), from the Python set up by `scripts/setup.sh`.
//!
//! Python is `$WMR_PYTHON`, else `<workspace>/.venv/bin/python`. A missing
//! Python or package fails the tests (it does not skip them).

#[path = "../../test-support/python.rs"]
mod runner;

/// In a module of its own so that `scripts/test.sh` runs this slow suite as a
/// step of its own (`-- python::`) and skips it in the main run.
mod python {

    use super::runner::root;
    use std::path::{Path, PathBuf};
    use std::process::Command;
    use std::sync::OnceLock;

    fn wmr() -> &'static str {
        env!("CARGO_BIN_EXE_wmr")
    }

    /// A fresh scratch directory for one test.
    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("wmr-fmu-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// `wmr pack` into a shared directory, once per test binary.
    fn packed() -> &'static Path {
        static DIR: OnceLock<PathBuf> = OnceLock::new();
        DIR.get_or_init(|| {
            let d = scratch("pack");
            let out = Command::new(wmr())
                .args(["pack", "--out"])
                .arg(&d)
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "wmr pack failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            d
        })
    }

    fn run_python(script: &str, args: &[&std::ffi::OsStr]) -> String {
        super::runner::run_python(&["fmpy", "fmu_manipulation_toolbox"], script, args)
    }

    /// The models `wmr pack` writes (Robot, Formation, Kinematics, DistanceSensor,
    /// PositionDirection, FuzzyController).
    fn packed_models() -> Vec<String> {
        fmu_pack::packed_models()
            .expect("model metadata")
            .into_iter()
            .map(|m| m.model_name)
            .collect()
    }

    #[test]
    fn pack_writes_every_fmu_and_the_ssp() {
        let models = packed_models();
        for m in [
            "Robot",
            "Formation",
            "Kinematics",
            "DistanceSensor",
            "PositionDirection",
            "FuzzyController",
        ] {
            assert!(models.iter().any(|n| n == m), "{m} is not packed");
        }
        for m in &models {
            assert!(
                packed().join(format!("{m}.fmu")).is_file(),
                "{m}.fmu missing"
            );
        }
        assert!(packed().join("Robot.ssp").is_file(), "Robot.ssp missing");
    }

    #[test]
    fn fmpy_validate_and_fmutool_check_pass_for_every_packed_fmu() {
        let models = packed_models();
        let files: Vec<PathBuf> = models
            .iter()
            .map(|m| packed().join(format!("{m}.fmu")))
            .collect();
        let args: Vec<&std::ffi::OsStr> = files.iter().map(|p| p.as_os_str()).collect();
        let text = run_python("check_fmus.py", &args);
        assert!(
            text.contains(&format!("{} passed, 0 failed", models.len())),
            "{text}"
        );
    }

    fn simulate_json(scenario: &Path, dir: &Path) -> PathBuf {
        let out = Command::new(wmr())
            .arg("simulate")
            .arg(scenario)
            .arg("--json")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "wmr simulate {} failed: {}",
            scenario.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let p = dir.join(format!(
            "{}.json",
            scenario.file_stem().unwrap().to_string_lossy()
        ));
        std::fs::write(&p, &out.stdout).unwrap();
        p
    }

    #[test]
    fn robot_fmu_in_fmpy_reproduces_wmr_simulate() {
        let dir = scratch("robot-vs-sim");
        let fmu = packed().join("Robot.fmu");
        for fig in ["fig15", "fig16", "fig17"] {
            let scenario = root().join(format!("scenarios/{fig}.toml"));
            let json = simulate_json(&scenario, &dir);
            let text = run_python(
                "robot_vs_simulate.py",
                &[fmu.as_os_str(), scenario.as_os_str(), json.as_os_str()],
            );
            assert!(text.contains("1 passed, 0 failed"), "{text}");
        }
    }

    #[test]
    fn robot_ssp_in_fmpy_reaches_the_fig16_target_like_robot_fmu() {
        let ssp = packed().join("Robot.ssp");
        let fmu = packed().join("Robot.fmu");
        let scenario = root().join("scenarios/fig16.toml");
        let text = run_python(
            "ssp_fig16.py",
            &[ssp.as_os_str(), fmu.as_os_str(), scenario.as_os_str()],
        );
        assert!(text.contains("1 passed, 0 failed"), "{text}");
    }

    #[test]
    fn robot_ssp_with_its_bound_parameter_set_reaches_the_fig15_target_without_collision() {
        let ssp = packed().join("Robot.ssp");
        let text = run_python("ssp_fig15.py", &[ssp.as_os_str()]);
        for line in [
            "SystemStructure.ssd: valid against SystemStructureDescription.xsd",
            "resources/Robot.ssv: valid against SystemStructureParameterValues.xsd",
            "every component input connected",
            "1 passed, 0 failed",
        ] {
            assert!(text.contains(line), "{line:?} missing:\n{text}");
        }
    }

    #[test]
    fn formation_fmu_in_fmpy_reproduces_wmr_simulate_of_fig19() {
        let dir = scratch("formation-vs-sim");
        let fmu = packed().join("Formation.fmu");
        let scenario = root().join("scenarios/fig19.toml");
        let json = simulate_json(&scenario, &dir);
        let text = run_python(
            "formation_vs_simulate.py",
            &[fmu.as_os_str(), scenario.as_os_str(), json.as_os_str()],
        );
        assert!(text.contains("1 passed, 0 failed"), "{text}");
    }

    #[test]
    fn robot_fmu_in_fmpy_is_independent_of_the_communication_step_on_fig15() {
        let fmu = packed().join("Robot.fmu");
        let scenario = root().join("scenarios/fig15.toml");
        let text = run_python(
            "step_independence.py",
            &["robot".as_ref(), fmu.as_os_str(), scenario.as_os_str()],
        );
        assert!(text.contains("1 passed, 0 failed"), "{text}");
    }

    #[test]
    fn formation_fmu_in_fmpy_is_independent_of_the_communication_step_on_fig19() {
        let fmu = packed().join("Formation.fmu");
        let scenario = root().join("scenarios/fig19.toml");
        let text = run_python(
            "step_independence.py",
            &["formation".as_ref(), fmu.as_os_str(), scenario.as_os_str()],
        );
        assert!(text.contains("1 passed, 0 failed"), "{text}");
    }

    #[test]
    fn pack_with_three_followers_gives_a_formation_that_reaches_the_target() {
        let d = scratch("followers3");
        let out = Command::new(wmr())
            .args(["pack", "--followers", "3", "--out"])
            .arg(&d)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "wmr pack --followers 3 failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let fmu = d.join("Formation.fmu");
        let scenario = root().join("scenarios/fig19.toml");
        let text = run_python(
            "step_independence.py",
            &[
                "formation".as_ref(),
                fmu.as_os_str(),
                scenario.as_os_str(),
                "3".as_ref(),
            ],
        );
        assert!(text.contains("follower[3]"), "{text}");
        assert!(text.contains("1 passed, 0 failed"), "{text}");
        let bad = Command::new(wmr())
            .args(["pack", "--followers", "0", "--out"])
            .arg(&d)
            .output()
            .unwrap();
        assert!(!bad.status.success(), "--followers 0 must be refused");
    }
}
