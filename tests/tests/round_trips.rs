//! FMU state round trips and fmi2Reset: every restored or reset run must repeat the
//! original bit for bit.

mod common;
use common::*;
use integration_tests::model_description::VarType;

const N: usize = 100;

fn started(model: &str, name: &str) -> (Instance, f64) {
    let fmu = loaded(model);
    let inst = ready_with(&fmu, name, &user_start_values(model));
    (inst, step_size(&fmu))
}

fn real_inputs(inst: &Instance) -> Vec<(String, f64)> {
    let names: Vec<String> = inst
        .fmu()
        .description()
        .with_causality("input")
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.name.clone())
        .collect();
    names
        .into_iter()
        .map(|n| {
            let v = inst.get_real(&n).unwrap();
            (n, v)
        })
        .collect()
}

#[test]
fn get_and_set_fmu_state_repeats_the_next_steps_bitwise() {
    for model in MODELS {
        let (inst, h) = started(model, "state");
        sequences::steps(&inst, 0.0, h, N).unwrap_or_else(|e| panic!("{model}: {e}"));
        let saved = inst.get_state().unwrap_or_else(|e| panic!("{model}: {e}"));
        let t = N as f64 * h;
        let inputs = real_inputs(&inst);
        let first = sequences::steps(&inst, t, h, N).unwrap();
        // Change every input after the save point (staying inside its max): the
        // restore must bring them back.
        for (name, v) in &inputs {
            let max = inst.variable(name).unwrap().max.unwrap_or(f64::INFINITY);
            let other = if v + 1.5 <= max { v + 1.5 } else { v - 1.5 };
            inst.set_real(name, other)
                .unwrap_or_else(|e| panic!("{model}: {name} = {other}: {e}"));
        }
        sequences::steps(&inst, 2.0 * t, h, 3).unwrap();
        inst.set_state(&saved)
            .unwrap_or_else(|e| panic!("{model}: {e}"));
        assert_eq!(real_inputs(&inst), inputs, "{model}: inputs not restored");
        let last_time = inst.get_real_status(FMI2_LAST_SUCCESSFUL_TIME).unwrap();
        assert!(
            (last_time - t).abs() < 1e-9,
            "{model}: time restored to {last_time}, not {t}"
        );
        let again = sequences::steps(&inst, t, h, N).unwrap_or_else(|e| panic!("{model}: {e}"));
        assert_same_run(&format!("{model} restored"), &first, &again);
        if matches!(model, "Robot" | "Formation" | "Kinematics") {
            assert!(
                first[0] != first[N - 1],
                "{model}: outputs never changed, the test proves nothing"
            );
        }
        // Overwriting an existing state in place, then restoring it, works the same way.
        let mut slot = saved;
        inst.update_state(&mut slot).unwrap();
        let t2 = 2.0 * N as f64 * h;
        let third = sequences::steps(&inst, t2, h, 10).unwrap();
        inst.set_state(&slot).unwrap();
        let fourth = sequences::steps(&inst, t2, h, 10).unwrap();
        assert_same_run(&format!("{model} in-place state"), &third, &fourth);
    }
}

#[test]
fn serialize_free_deserialize_repeats_the_next_steps_bitwise() {
    for model in MODELS {
        let (inst, h) = started(model, "serialize");
        sequences::steps(&inst, 0.0, h, N).unwrap();
        let state = inst.get_state().unwrap();
        let blob = inst
            .serialize(&state)
            .unwrap_or_else(|e| panic!("{model}: {e}"));
        assert!(!blob.is_empty(), "{model}: empty blob");
        drop(state); // fmi2FreeFMUstate
        let t = N as f64 * h;
        let first = sequences::steps(&inst, t, h, N).unwrap();
        inst.free(); // fmi2FreeInstance: nothing of the original survives

        // A new instance that was initialized with other values: the blob carries
        // everything, parameters included.
        let fmu = loaded(model);
        let other = ready_with::<&str>(&fmu, "deserialized", &[]);
        let restored = other
            .deserialize(&blob)
            .unwrap_or_else(|e| panic!("{model}: {e}"));
        other
            .set_state(&restored)
            .unwrap_or_else(|e| panic!("{model}: {e}"));
        drop(restored);
        let again = sequences::steps(&other, t, h, N).unwrap_or_else(|e| panic!("{model}: {e}"));
        assert_same_run(&format!("{model} deserialized"), &first, &again);

        // A never-initialized instance accepts the state too (SetFMUstate is allowed
        // in every state but fatal).
        let blank = fmu.instantiate("blank").unwrap();
        let restored = blank.deserialize(&blob).unwrap();
        blank
            .set_state(&restored)
            .unwrap_or_else(|e| panic!("{model}: {e}; {:#?}", blank.logs()));
        drop(restored);
        let third = sequences::steps(&blank, t, h, N).unwrap_or_else(|e| panic!("{model}: {e}"));
        assert_same_run(&format!("{model} blank"), &first, &third);
    }
}

fn parse_start(var: &integration_tests::model_description::ScalarVariable) -> Option<Value> {
    let s = var.start.as_deref()?;
    Some(match var.var_type {
        VarType::Real => Value::Real(s.parse().ok()?),
        VarType::Integer | VarType::Enumeration => Value::Integer(s.parse().ok()?),
        VarType::Boolean => Value::Boolean(s == "true" || s == "1"),
        VarType::String => Value::String(s.to_owned()),
    })
}

#[test]
fn reset_after_terminate_then_a_full_run_equals_a_fresh_instance() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        // Run with user values, terminate, reset.
        let (inst, _) = started(model, "reset");
        sequences::steps(&inst, 0.0, h, N).unwrap();
        assert_eq!(inst.terminate(), Status::Ok, "{model}");
        assert_eq!(inst.reset(), Status::Ok, "{model}: {:#?}", inst.logs());
        // Every parameter and input is back at its declared start value (readable
        // from initialization mode on: fmi2Get* is illegal in state instantiated).
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_init(), Status::Ok, "{model}: {:#?}", inst.logs());
        for var in &fmu.description().variables {
            if matches!(var.causality.as_str(), "parameter" | "input") {
                if let Some(start) = parse_start(var) {
                    assert_eq!(
                        inst.get(&var.name).unwrap(),
                        start,
                        "{model}: {} after reset",
                        var.name
                    );
                }
            }
        }
        // A full run with the defaults equals a fresh instance with the defaults.
        assert_eq!(inst.exit_init(), Status::Ok, "{model}: {:#?}", inst.logs());
        let after_reset = sequences::steps(&inst, 0.0, h, N).unwrap();
        let fresh = ready_with::<&str>(&fmu, "fresh", &[]);
        let reference = sequences::steps(&fresh, 0.0, h, N).unwrap();
        assert_same_run(&format!("{model} reset"), &after_reset, &reference);
        // And the user-value run repeats too after a second reset.
        assert_eq!(inst.terminate(), Status::Ok);
        assert_eq!(inst.reset(), Status::Ok);
        let (user, _) = started(model, "user-fresh");
        let want = sequences::steps(&user, 0.0, h, N).unwrap();
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        for (n, v) in user_start_values(model) {
            inst.set(&n, &v).unwrap();
        }
        assert_eq!(inst.init(), Status::Ok);
        let got = sequences::steps(&inst, 0.0, h, N).unwrap();
        assert_same_run(&format!("{model} second reset"), &got, &want);
    }
}
