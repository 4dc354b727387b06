//! Every FMU from `wmr pack`, run end to end through the C ABI with the call sequences
//! of fmpy and of the Reference FMUs' fmusim.

mod common;
use common::*;
use integration_tests::library::SYMBOLS;
use std::process::Command;

fn user_experiment(model: &str) -> Experiment {
    let fmu = loaded(model);
    let mut exp = experiment(&fmu, 5.0);
    exp.start_values = user_start_values(model);
    exp
}

#[test]
fn all_six_fmus_bind_34_symbols_and_identify_as_fmi2() {
    assert_eq!(SYMBOLS.len(), 34);
    for model in MODELS {
        let fmu = loaded(model); // binding fails loudly if any of the 34 is missing
        let md = fmu.description();
        assert_eq!(md.fmi_version, "2.0", "{model}");
        assert_eq!(
            md.model_identifier(),
            Some(model),
            "{model}: .so named after modelIdentifier"
        );
        assert!(!md.guid.is_empty(), "{model}: GUID");
        let cs = md.co_simulation.as_ref().expect("CoSimulation element");
        assert!(
            cs.can_handle_variable_step && cs.can_get_and_set_state && cs.can_serialize_state,
            "{model}: capabilities {cs:?}"
        );
        // The zip layout masters rely on.
        let names = integration_tests::archive::extract(
            &workspace::fmu_path(model),
            &workspace::scratch_dir().join(format!("{model}-layout")),
        )
        .unwrap();
        for part in [
            "modelDescription.xml".to_owned(),
            format!("binaries/linux64/{model}.so"),
            "documentation/index.html".to_owned(),
        ] {
            assert!(names.contains(&part), "{model}.fmu lacks {part}: {names:?}");
        }
        assert_eq!(fmu.library.version().as_deref(), Some("2.0"), "{model}");
        assert_eq!(
            fmu.library.types_platform().as_deref(),
            Some("default"),
            "{model}"
        );
        assert!(
            md.with_causality("output").count() > 0,
            "{model}: has outputs"
        );
        assert_eq!(
            md.output_indices.len(),
            md.with_causality("output").count(),
            "{model}: one ModelStructure/Outputs entry per output"
        );
    }
}

#[test]
fn fmpy_sequence_runs_every_fmu() {
    for model in MODELS {
        let fmu = loaded(model);
        let exp = user_experiment(model);
        let run = sequences::fmpy(&fmu, &exp).unwrap_or_else(|e| panic!("{model}: {e}"));
        let expected_samples = ((exp.stop - exp.start) / exp.step).round() as usize + 1;
        assert_eq!(run.samples.len(), expected_samples, "{model}: samples");
        let last = run.samples.last().unwrap();
        assert!(
            (last.time - exp.stop).abs() < 1e-9,
            "{model}: ends at stop time"
        );
        for s in &run.samples {
            assert!(
                non_finite(&s.outputs).is_empty(),
                "{model} t={}: {:?}",
                s.time,
                non_finite(&s.outputs)
            );
        }
        let bad: Vec<_> = run
            .logs
            .iter()
            .filter(|m| m.status >= Status::Warning)
            .collect();
        assert!(bad.is_empty(), "{model}: a clean run logged {bad:#?}");
        // The outputs must actually evolve over 5 s for every model except the pure
        // functions of constant inputs.
        if !matches!(
            model,
            "DistanceSensor" | "PositionDirection" | "FuzzyController"
        ) {
            assert_ne!(
                run.samples[0].outputs, last.outputs,
                "{model}: outputs never changed"
            );
        }
    }
}

#[test]
fn fmusim_sequence_agrees_with_fmpy_sequence() {
    for model in MODELS {
        let fmu = loaded(model);
        let exp = user_experiment(model);
        let a = sequences::fmpy(&fmu, &exp).unwrap_or_else(|e| panic!("{model} fmpy: {e}"));
        let b = sequences::fmusim(&fmu, &exp).unwrap_or_else(|e| panic!("{model} fmusim: {e}"));
        assert_eq!(a.samples.len(), b.samples.len(), "{model}");
        for (sa, sb) in a.samples.iter().zip(&b.samples) {
            assert!((sa.time - sb.time).abs() < 1e-9);
            for ((name, va), (_, vb)) in sa.outputs.iter().zip(&sb.outputs) {
                let same = match (va, vb) {
                    // fmpy's step sizes differ from fmusim's by a few ULPs.
                    (Value::Real(x), Value::Real(y)) => (x - y).abs() <= 1e-9 * x.abs().max(1.0),
                    _ => va == vb,
                };
                assert!(
                    same,
                    "{model} t={}: {name} fmpy {va} vs fmusim {vb}",
                    sa.time
                );
            }
        }
    }
}

#[test]
fn kinematics_follows_the_differential_drive_equations() {
    // Equal wheel speeds: a straight line of length v·t, heading unchanged.
    let fmu = loaded("Kinematics");
    let inst = ready_with::<&str>(&fmu, "straight", &[]);
    inst.set_real("v_left", 12.0).unwrap();
    inst.set_real("v_right", 12.0).unwrap();
    let (x0, y0, th0) = (
        inst.get_real("x").unwrap(),
        inst.get_real("y").unwrap(),
        inst.get_real("theta").unwrap(),
    );
    let h = step_size(&fmu);
    let n = (2.0 / h).round() as usize;
    sequences::steps(&inst, 0.0, h, n).unwrap();
    let (x, y, th) = (
        inst.get_real("x").unwrap(),
        inst.get_real("y").unwrap(),
        inst.get_real("theta").unwrap(),
    );
    let travelled = ((x - x0).powi(2) + (y - y0).powi(2)).sqrt();
    assert!(
        (travelled - 24.0).abs() < 1e-9,
        "travelled {travelled} cm in 2 s at 12 cm/s"
    );
    assert!(
        (th - th0).abs() < 1e-12,
        "heading changed from {th0} to {th}"
    );
}

#[test]
fn position_direction_computes_distance_to_target() {
    let fmu = loaded("PositionDirection");
    let inst = ready_with(
        &fmu,
        "pd",
        &[
            ("x", Value::Real(0.0)),
            ("y", Value::Real(0.0)),
            ("target_x", Value::Real(30.0)),
            ("target_y", Value::Real(40.0)),
        ],
    );
    sequences::steps(&inst, 0.0, step_size(&fmu), 1).unwrap();
    let d = inst.get_real("delta_d").unwrap();
    assert!((d - 50.0).abs() < 1e-9, "delta_d = {d}, expected 50");
}

#[test]
fn robot_approaches_its_target_without_collision_in_open_field() {
    let fmu = loaded("Robot");
    let mut exp = experiment(&fmu, 20.0);
    exp.start_values = vec![
        ("target_x".into(), Value::Real(100.0)),
        ("target_y".into(), Value::Real(100.0)),
        ("obstacles".into(), Value::String(String::new())),
    ];
    let run = sequences::fmpy(&fmu, &exp).unwrap_or_else(|e| panic!("{e}"));
    let first = run.samples.first().unwrap().real("delta_d");
    let last = run.samples.last().unwrap();
    assert!(
        last.real("delta_d") < 0.5 * first,
        "delta_d {first} -> {}",
        last.real("delta_d")
    );
    assert_eq!(last.get("collisions"), Some(&Value::Integer(0)));
}

/// The host's fmpy sequence is the real fmpy's: fmpy 0.3.32 itself, run on the same
/// FMU with the same start values, records bitwise the same outputs.
#[test]
fn host_fmpy_sequence_matches_real_fmpy() {
    let python = workspace::python();
    for model in ["Kinematics", "Robot"] {
        let fmu = loaded(model);
        let exp = user_experiment(model);
        let ours = sequences::fmpy(&fmu, &exp).unwrap_or_else(|e| panic!("{model}: {e}"));
        let start: serde_json::Map<String, serde_json::Value> = exp
            .start_values
            .iter()
            .map(|(n, v)| {
                let j = match v {
                    Value::Real(x) => serde_json::json!(x),
                    Value::Integer(i) => serde_json::json!(i),
                    Value::Boolean(b) => serde_json::json!(b),
                    Value::String(s) => serde_json::json!(s),
                };
                (n.clone(), j)
            })
            .collect();
        let script = r#"
import json, sys, fmpy, numpy
path, stop, step, start = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), json.loads(sys.argv[4])
r = fmpy.simulate_fmu(path, stop_time=stop, output_interval=step, start_values=start)
# Bit patterns as integers: JSON float text would not round-trip every last bit.
print(json.dumps({n: numpy.asarray(r[n], dtype='<f8').view('<u8').tolist() for n in r.dtype.names}))
"#;
        let out = Command::new(&python)
            .args(["-c", script])
            .arg(workspace::fmu_path(model))
            .arg(exp.stop.to_string())
            .arg(exp.step.to_string())
            .arg(serde_json::Value::Object(start).to_string())
            .output()
            .expect("run fmpy");
        assert!(
            out.status.success(),
            "{model}: fmpy failed (run `bash scripts/setup.sh` if fmpy is missing):\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let bits: std::collections::HashMap<String, Vec<u64>> =
            serde_json::from_slice(&out.stdout).expect("fmpy JSON");
        let theirs: std::collections::HashMap<String, Vec<f64>> = bits
            .into_iter()
            .map(|(n, col)| (n, col.into_iter().map(f64::from_bits).collect()))
            .collect();
        let times = &theirs["time"];
        assert_eq!(times.len(), ours.samples.len(), "{model}: sample count");
        for (k, sample) in ours.samples.iter().enumerate() {
            assert_eq!(
                times[k].to_bits(),
                sample.time.to_bits(),
                "{model}: time {k}"
            );
            for (name, value) in &sample.outputs {
                let Some(col) = theirs.get(name) else {
                    continue;
                };
                let mine = match value {
                    Value::Real(x) => *x,
                    Value::Integer(i) => f64::from(*i),
                    Value::Boolean(b) => f64::from(u8::from(*b)),
                    Value::String(_) => continue,
                };
                assert_eq!(
                    col[k].to_bits(),
                    mine.to_bits(),
                    "{model} t={}: {name} fmpy {} host {mine}",
                    sample.time,
                    col[k]
                );
            }
        }
    }
}

#[test]
fn logging_follows_logging_on_and_set_debug_logging_categories() {
    let fmu = loaded("Kinematics");
    let h = step_size(&fmu);
    // loggingOn = false (as fmpy instantiates): no call traces, but refusals still say why.
    let mut opts = fmu.options("quiet");
    opts.logging_on = false;
    let quiet = fmu.instantiate_with(&opts).unwrap();
    assert_eq!(quiet.setup(None, 0.0, None), Status::Ok);
    assert_eq!(quiet.init(), Status::Ok);
    assert_eq!(quiet.step(0.0, h), Status::Ok);
    assert!(quiet.logs().is_empty(), "{:#?}", quiet.logs());
    assert_eq!(quiet.step(0.0, h), Status::Error);
    assert_logged("quiet", &quiet.logs(), Status::Error, &["fmi2DoStep"]);

    // Switching on one category shows exactly that category.
    let inst = fmu.instantiate_with(&opts).unwrap();
    assert_eq!(inst.set_debug_logging(true, &["logCalls"]), Status::Ok);
    assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
    assert_eq!(inst.init(), Status::Ok);
    assert_eq!(inst.step(0.0, h), Status::Ok);
    let logs = inst.take_logs();
    assert_logged("logCalls", &logs, Status::Ok, &["fmi2DoStep"]);
    assert!(logs.iter().all(|m| m.category == "logCalls"), "{logs:#?}");
    // ...and off again.
    assert_eq!(inst.set_debug_logging(false, &["logCalls"]), Status::Ok);
    assert_eq!(inst.step(h, h), Status::Ok);
    assert!(inst.take_logs().is_empty());
    // An unknown category is a warning that names it.
    assert_eq!(
        inst.set_debug_logging(true, &["logNoSuchThing"]),
        Status::Warning
    );
    assert_logged(
        "unknown",
        &inst.logs(),
        Status::Warning,
        &["logNoSuchThing"],
    );
}
