//! Helpers shared by the integration test binaries.
#![allow(dead_code, unused_imports)]

pub use integration_tests::sequences::{self, Experiment, Run, Sample};
pub use integration_tests::types::*;
pub use integration_tests::workspace::{self, loaded, MODELS};
pub use integration_tests::{Callbacks, FmiError, Instance, LoadedFmu, LogMessage, Status, Value};
use std::sync::Arc;

/// The communication step of `fmu` (DefaultExperiment/@stepSize, else 0.05 s).
pub fn step_size(fmu: &LoadedFmu) -> f64 {
    fmu.description()
        .default_experiment
        .step_size
        .unwrap_or(0.05)
}

/// A plain experiment: declared start values, 0 to `stop`, the FMU's step size.
pub fn experiment(fmu: &LoadedFmu, stop: f64) -> Experiment {
    Experiment {
        start_values: Vec::new(),
        start: 0.0,
        stop,
        step: step_size(fmu),
    }
}

/// A fresh instance of `model`, set up from t = 0 and initialized; panics with the log
/// on any non-OK status.
pub fn ready(model: &str, name: &str) -> Instance {
    let fmu = loaded(model);
    ready_with::<&str>(&fmu, name, &[])
}

/// Like [`ready`], with start values applied before initialization.
pub fn ready_with<S: AsRef<str>>(
    fmu: &Arc<LoadedFmu>,
    name: &str,
    start: &[(S, Value)],
) -> Instance {
    let model = fmu.description().model_name.clone();
    let inst = fmu
        .instantiate(name)
        .unwrap_or_else(|e| panic!("{model}: {e}"));
    assert_eq!(
        inst.setup(None, 0.0, None),
        Status::Ok,
        "{model}: setup {:#?}",
        inst.logs()
    );
    for (n, v) in start {
        let n = n.as_ref();
        inst.set(n, v)
            .unwrap_or_else(|e| panic!("{model}: set {n}: {e}; {:#?}", inst.logs()));
    }
    assert_eq!(inst.init(), Status::Ok, "{model}: init {:#?}", inst.logs());
    inst
}

/// Asserts that some message has `status` and contains every word of `words`
/// (case-insensitive); shows the whole log otherwise.
pub fn assert_logged(context: &str, logs: &[LogMessage], status: Status, words: &[&str]) {
    let found = logs.iter().any(|m| {
        let text = m.message.to_lowercase();
        m.status == status && words.iter().all(|w| text.contains(&w.to_lowercase()))
    });
    assert!(
        found,
        "{context}: expected a {status} message containing {words:?}; log was:\n{}",
        logs.iter()
            .map(|m| format!("  {m}"))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// Proves the process and the FMU survived a misuse: a brand-new instance of `model`
/// still initializes and steps.
pub fn assert_still_works(model: &str) {
    let fmu = loaded(model);
    let inst = ready_with::<&str>(&fmu, "survivor", &[]);
    let h = step_size(&fmu);
    sequences::steps(&inst, 0.0, h, 3)
        .unwrap_or_else(|e| panic!("{model}: a fresh instance no longer steps: {e}"));
    assert_eq!(inst.terminate(), Status::Ok);
}

/// The Real outputs of a sample that are not finite.
pub fn non_finite(outputs: &[(String, Value)]) -> Vec<String> {
    outputs
        .iter()
        .filter(|(_, v)| matches!(v, Value::Real(x) if !x.is_finite()))
        .map(|(n, v)| format!("{n}={v}"))
        .collect()
}

/// Start values a user would pass (fmpy's `start_values`), per model.
pub fn user_start_values(model: &str) -> Vec<(String, Value)> {
    let s = |n: &str, v: Value| (n.to_owned(), v);
    match model {
        "Robot" => vec![
            s("target_x", Value::Real(120.0)),
            s("target_y", Value::Real(150.0)),
            s(
                "obstacles",
                Value::String("60 40 60 90; -30 100 30 100".into()),
            ),
        ],
        "DistanceSensor" => vec![
            s(
                "obstacles",
                Value::String("-50 20 50 20; 25 -10 25 60".into()),
            ),
            s("v_left", Value::Real(6.0)),
            s("v_right", Value::Real(6.0)),
        ],
        "FuzzyController" => vec![
            s("left", Value::Real(30.0)),
            s("front", Value::Real(30.0)),
            s("right", Value::Real(30.0)),
            s("delta_d", Value::Real(100.0)),
            s("delta_theta", Value::Real(0.2)),
        ],
        "Kinematics" => vec![
            s("v_left", Value::Real(10.0)),
            s("v_right", Value::Real(8.0)),
        ],
        "PositionDirection" => vec![
            s("target_x", Value::Real(30.0)),
            s("target_y", Value::Real(40.0)),
        ],
        _ => Vec::new(),
    }
}

/// The variable each model's variants differ in, and the offset per variant.
pub fn knob(model: &str) -> (&'static str, f64) {
    match model {
        "Robot" => ("target_x", 7.5),
        "Formation" => ("leader.x0", 5.0),
        "Kinematics" => ("v_left", 0.75),
        "DistanceSensor" => ("y", 0.75),
        "PositionDirection" => ("x", 0.75),
        "FuzzyController" => ("delta_theta", 0.1),
        other => panic!("no knob for {other}"),
    }
}

/// Asserts two recorded runs are bitwise identical, naming the first difference
/// instead of dumping both runs.
pub fn assert_same_run(context: &str, a: &[Vec<(String, Value)>], b: &[Vec<(String, Value)>]) {
    assert_eq!(a.len(), b.len(), "{context}: run lengths differ");
    for (k, (sa, sb)) in a.iter().zip(b).enumerate() {
        for ((name, va), (_, vb)) in sa.iter().zip(sb) {
            assert!(
                va == vb,
                "{context}: first difference after step {}: {name} {va} vs {vb}",
                k + 1
            );
        }
        assert_eq!(
            sa.len(),
            sb.len(),
            "{context}: output counts differ at step {}",
            k + 1
        );
    }
}
