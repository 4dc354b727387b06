//! After fmi2Error, through the C ABI: fmi2Reset and fmi2SetFMUstate bring an
//! instance back, fmi2FreeInstance always works, and the log says what happened
//! with the status each call really returned.

mod common;
use common::*;
use integration_tests::logging;
use integration_tests::model_description::VarType;

/// The first Real input of `fmu`, else its first Real parameter.
fn settable_real(fmu: &LoadedFmu) -> String {
    let vars = &fmu.description().variables;
    ["input", "parameter"]
        .iter()
        .find_map(|c| {
            vars.iter()
                .find(|v| v.causality == *c && v.var_type == VarType::Real)
        })
        .map(|v| v.name.clone())
        .expect("every FMU has a settable Real")
}

#[test]
fn set_real_nan_is_an_error_then_reset_initialize_and_100_steps_work() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        let name = settable_real(&fmu);
        let inst = fmu.instantiate("nan-reset").unwrap();
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        let e = inst.set_real(&name, f64::NAN).unwrap_err();
        assert_eq!(e.status(), Some(Status::Error), "{model}: {name} = NaN");
        assert_logged(model, &inst.logs(), Status::Error, &[&name, "NaN"]);
        // In state error, FMI 2.0 allows no fmi2Terminate; the refusal says what does work.
        assert_eq!(inst.terminate(), Status::Error, "{model}");
        assert_logged(
            model,
            &inst.logs(),
            Status::Error,
            &[
                "fmi2Terminate",
                "state error",
                "fmi2Reset",
                "fmi2SetFMUstate",
            ],
        );
        assert_eq!(inst.reset(), Status::Ok, "{model}: {:#?}", inst.logs());
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_init(), Status::Ok, "{model}");
        assert_eq!(inst.exit_init(), Status::Ok, "{model}: {:#?}", inst.logs());
        let run = sequences::steps(&inst, 0.0, h, 100)
            .unwrap_or_else(|e| panic!("{model}: {e}: {:#?}", inst.logs()));
        assert_eq!(run.len(), 100);
        // The reset instance runs exactly like a fresh one.
        let fresh = ready(model, "fresh");
        let again = sequences::steps(&fresh, 0.0, h, 100).unwrap();
        assert_eq!(
            run, again,
            "{model}: a reset instance differs from a fresh one"
        );
        assert_eq!(inst.terminate(), Status::Ok);
        inst.free();
    }
}

#[test]
fn set_fmu_state_after_an_error_restores_the_saved_state() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        let inst = ready(model, "restore");
        sequences::steps(&inst, 0.0, h, 10).unwrap();
        let saved = inst.get_state().unwrap();
        let expected = sequences::steps(&inst, 10.0 * h, h, 20).unwrap();
        assert_eq!(inst.step(0.0, -1.0), Status::Error);
        assert_eq!(
            inst.set_state(&saved),
            Ok(()),
            "{model}: {:#?}",
            inst.logs()
        );
        // Back in stepComplete at t = 10 h: the steps after it repeat bit for bit.
        let again = sequences::steps(&inst, 10.0 * h, h, 20)
            .unwrap_or_else(|e| panic!("{model}: {e}: {:#?}", inst.logs()));
        assert_eq!(again, expected, "{model}");
        assert_eq!(inst.terminate(), Status::Ok);
    }
}

#[test]
fn free_instance_works_in_every_state_and_instantiate_and_free_are_logged() {
    let fmu = loaded("Kinematics");
    let h = step_size(&fmu);
    for end in ["instantiated", "stepComplete", "error", "terminated"] {
        let mut opts = fmu.options(&format!("freed-in-{end}"));
        opts.callbacks = Callbacks::NullEnvironment;
        opts.logging_on = true;
        let inst = fmu.instantiate_with(&opts).unwrap();
        if end != "instantiated" {
            assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
            assert_eq!(inst.init(), Status::Ok);
        }
        match end {
            "error" => assert_eq!(inst.step(0.0, -h), Status::Error),
            "terminated" => assert_eq!(inst.terminate(), Status::Ok),
            _ => {}
        }
        inst.free();
        let mine: Vec<_> = logging::orphan_messages()
            .into_iter()
            .filter(|m| m.instance == opts.name)
            .collect();
        assert_logged(end, &mine, Status::Ok, &["fmi2Instantiate", "Kinematics"]);
        assert_logged(
            end,
            &mine,
            Status::Ok,
            &["fmi2FreeInstance", &format!("state {end}")],
        );
    }
}

#[test]
fn log_lines_carry_the_status_after_the_check_in_plain_words() {
    let fmu = loaded("Robot");
    let h = step_size(&fmu);
    let mut opts = fmu.options("plain");
    opts.logging_on = true;
    let inst = fmu.instantiate_with(&opts).unwrap();
    assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
    assert_eq!(inst.init(), Status::Ok);
    assert_eq!(inst.step(0.0, h), Status::Ok);
    assert_eq!(inst.step(h, -1.0), Status::Error);
    let logs = inst.logs();
    let bad_step: Vec<_> = logs.iter().filter(|m| m.message.contains("h=-1")).collect();
    // One line for the refused step, with its real status, and no "OK" before the check.
    assert_eq!(bad_step.len(), 1, "{logs:#?}");
    assert_eq!(bad_step[0].status, Status::Error);
    assert!(
        bad_step[0].message.contains("error: communicationStepSize"),
        "{logs:#?}"
    );
    let good = format!("fmi2DoStep(t=0, h={h}): OK");
    assert_logged("step", &logs, Status::Ok, &[&good]);
    assert_logged("setup", &logs, Status::Ok, &["stopTime=undefined"]);
    // No Rust Debug formatting anywhere, after misuses of every kind.
    assert_eq!(inst.reset(), Status::Ok);
    assert!(inst.set_real("target_x", f64::INFINITY).is_err());
    assert_eq!(inst.reset(), Status::Ok);
    assert!(inst.set_string("obstacles", "abuse").is_err());
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.setup(None, 0.0, Some(1.0)), Status::Ok);
    assert_eq!(inst.init(), Status::Ok);
    assert!(inst.get_reals(&[9999]).is_err());
    assert_eq!(inst.terminate(), Status::Error);
    assert_logged("misuse", &inst.logs(), Status::Error, &["infinity"]);
    assert_logged("misuse", &inst.logs(), Status::Error, &["\"abuse\""]);
    for m in inst.logs() {
        for debug in ["Some(", "None", "\\\"", "Err(", "Ok("] {
            assert!(!m.message.contains(debug), "Debug text in {m}");
        }
    }
}
