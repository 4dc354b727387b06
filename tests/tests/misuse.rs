//! How masters really misuse the C ABI. Each test asserts the returned status, the
//! logged reason, and that the process (and the FMU) survives.

mod common;
use common::*;
use integration_tests::model_description::VarType;

// ---------------------------------------------------------------- fmi2Instantiate

#[test]
fn instantiate_with_a_wrong_guid_returns_null_and_logs_why() {
    for model in MODELS {
        let fmu = loaded(model);
        let mut opts = fmu.options("wrong-guid");
        opts.guid = Some("{00000000-0000-0000-0000-000000000000}".into());
        let err = fmu.instantiate_with(&opts).expect_err(model);
        assert_logged(model, &err.logs, Status::Error, &["guid"]);
        assert_still_works(model);
    }
}

#[test]
fn instantiate_as_model_exchange_returns_null_and_logs_why() {
    for model in MODELS {
        let fmu = loaded(model);
        let mut opts = fmu.options("model-exchange");
        opts.fmu_type = FMI2_MODEL_EXCHANGE;
        let err = fmu.instantiate_with(&opts).expect_err(model);
        assert_logged(model, &err.logs, Status::Error, &["exchange"]);
        assert_still_works(model);
    }
}

#[test]
fn instantiate_with_null_callbacks_returns_null() {
    for model in MODELS {
        let fmu = loaded(model);
        let mut opts = fmu.options("no-callbacks");
        opts.callbacks = Callbacks::NullPointer;
        let err = fmu.instantiate_with(&opts).expect_err(model);
        assert!(
            err.logs.is_empty(),
            "{model}: nothing can be logged without a logger"
        );
        assert_still_works(model);
    }
}

#[test]
fn instantiate_with_an_unreadable_resource_location_returns_null_and_logs_why() {
    // The models that ship resources (their rule bases) must refuse to come up
    // without them.
    let mut checked = Vec::new();
    for model in MODELS {
        let fmu = loaded(model);
        let ships_resources = std::fs::read_dir(&fmu.unpacked.resources)
            .map(|mut d| d.next().is_some())
            .unwrap_or(false);
        if !ships_resources {
            continue;
        }
        checked.push(model);
        for uri in [
            "file:///nonexistent/fmihost/resources".to_owned(),
            "file:///nonexistent/fmihost/resources/".to_owned(),
            "http://example.com/resources".to_owned(),
            "not a uri at all".to_owned(),
        ] {
            let mut opts = fmu.options("bad-resources");
            opts.resource_uri = Some(uri.clone());
            let err = fmu
                .instantiate_with(&opts)
                .expect_err(&format!("{model} with {uri}"));
            assert_logged(
                &format!("{model} {uri}"),
                &err.logs,
                Status::Error,
                &["resource"],
            );
        }
        let mut opts = fmu.options("null-resources");
        opts.resource_uri = None;
        let err = fmu.instantiate_with(&opts).expect_err(model);
        assert_logged(model, &err.logs, Status::Error, &["resource"]);
        assert_still_works(model);
    }
    for needed in ["Robot", "FuzzyController"] {
        assert!(checked.contains(&needed), "{needed} ships no resources/");
    }
}

#[test]
fn every_accepted_resource_uri_form_instantiates() {
    // file:///p, file:///p/, file:/p and file://localhost/p, percent-encoded.
    let fmu = loaded("Robot");
    let plain = fmu.resource_uri(false);
    let path = plain.strip_prefix("file://").unwrap();
    for uri in [
        plain.clone(),
        format!("{plain}/"),
        format!("file:{path}"),
        format!("file://localhost{path}"),
    ] {
        let mut opts = fmu.options("uri-forms");
        opts.resource_uri = Some(uri.clone());
        let inst = fmu
            .instantiate_with(&opts)
            .unwrap_or_else(|e| panic!("{uri}: {e}"));
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        assert_eq!(inst.init(), Status::Ok, "{uri}: {:#?}", inst.logs());
    }
    // A directory with a space in its name arrives percent-encoded.
    let spaced = workspace::scratch_dir().join("with space");
    let _ = std::fs::remove_dir_all(&spaced);
    std::fs::create_dir_all(&spaced).unwrap();
    integration_tests::archive::extract(&workspace::fmu_path("Robot"), &spaced).unwrap();
    let uri = integration_tests::instance::file_uri(&spaced.join("resources"), false);
    assert!(uri.contains("%20"), "{uri}");
    let mut opts = fmu.options("percent");
    opts.resource_uri = Some(uri.clone());
    let inst = fmu
        .instantiate_with(&opts)
        .unwrap_or_else(|e| panic!("{uri}: {e}"));
    assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
    assert_eq!(inst.init(), Status::Ok, "{uri}: {:#?}", inst.logs());
}

// ---------------------------------------------------------------- call order

#[test]
fn do_step_before_exit_initialization_mode_is_an_error() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        // Straight after instantiation.
        let inst = fmu.instantiate("early-step").unwrap();
        assert_eq!(
            inst.step(0.0, h),
            Status::Error,
            "{model}: DoStep when instantiated"
        );
        assert_logged(model, &inst.logs(), Status::Error, &["fmi2DoStep"]);
        // Inside initialization mode.
        let inst = fmu.instantiate("init-step").unwrap();
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_init(), Status::Ok);
        assert_eq!(
            inst.step(0.0, h),
            Status::Error,
            "{model}: DoStep in initialization mode"
        );
        assert_logged(model, &inst.logs(), Status::Error, &["fmi2DoStep"]);
        // fmi2Reset recovers the instance.
        assert_eq!(inst.reset(), Status::Ok, "{model}: {:#?}", inst.logs());
        assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
        assert_eq!(inst.init(), Status::Ok, "{model}: {:#?}", inst.logs());
        assert_eq!(inst.step(0.0, h), Status::Ok, "{model}: {:#?}", inst.logs());
        assert_still_works(model);
    }
}

#[test]
fn terminate_twice_is_an_error() {
    for model in MODELS {
        let inst = ready(model, "twice");
        assert_eq!(inst.terminate(), Status::Ok, "{model}");
        assert_eq!(
            inst.terminate(),
            Status::Error,
            "{model}: second fmi2Terminate"
        );
        assert_logged(model, &inst.logs(), Status::Error, &["fmi2Terminate"]);
        // DoStep after Terminate is refused too.
        assert_eq!(
            inst.step(0.0, 0.01),
            Status::Error,
            "{model}: DoStep after Terminate"
        );
        assert_still_works(model);
    }
}

#[test]
fn setting_a_fixed_parameter_after_initialization_is_an_error() {
    let mut checked = 0;
    for model in MODELS {
        let fmu = loaded(model);
        let fixed: Vec<_> = fmu
            .description()
            .variables
            .iter()
            .filter(|v| v.causality == "parameter" && v.variability == "fixed")
            .cloned()
            .collect();
        for var in fixed {
            let inst = ready(model, "fixed");
            let before = inst.get(&var.name).unwrap();
            let attempt = match var.var_type {
                VarType::Real => inst.set_real(&var.name, 1.25),
                VarType::Integer | VarType::Enumeration => inst.set_integer(&var.name, 3),
                VarType::Boolean => inst.set_boolean(&var.name, true),
                VarType::String => inst.set_string(&var.name, "changed"),
            };
            assert_eq!(
                attempt.map_err(|e| e.status()),
                Err(Some(Status::Error)),
                "{model}: setting fixed {} after init",
                var.name
            );
            assert_logged(model, &inst.logs(), Status::Error, &[&var.name]);
            checked += 1;
            // The refused call changed nothing (fmi2Get* stays legal in state error).
            assert_eq!(
                inst.get(&var.name).unwrap(),
                before,
                "{model}: {}",
                var.name
            );
        }
        assert_still_works(model);
    }
    assert!(
        checked >= 6,
        "only {checked} fixed parameters found: the test proves little"
    );
}

// ---------------------------------------------------------------- arguments

#[test]
fn null_arrays_with_nvr_above_zero_are_errors() {
    for model in MODELS {
        let fmu = loaded(model);
        let md = fmu.description();
        let real = md
            .variables
            .iter()
            .find(|v| v.var_type == VarType::Real)
            .unwrap();
        let inst = ready(model, "null-arrays");
        let api = *inst.api();
        let c = inst.component();
        let vr = [real.value_reference];
        let mut out = [0.0f64; 1];
        let null_vr = std::ptr::null();
        let calls: [(&str, RawStatus); 6] = [
            // SAFETY: the FMU must reject NULL arrays before dereferencing them; the
            // non-NULL arguments are valid one-element arrays.
            ("fmi2GetReal", unsafe {
                (api.get_real)(c, null_vr, 1, out.as_mut_ptr())
            }),
            // SAFETY: as above.
            ("fmi2GetReal", unsafe {
                (api.get_real)(c, vr.as_ptr(), 1, std::ptr::null_mut())
            }),
            // SAFETY: as above.
            ("fmi2SetReal", unsafe {
                (api.set_real)(c, null_vr, 1, out.as_ptr())
            }),
            // SAFETY: as above.
            ("fmi2SetReal", unsafe {
                (api.set_real)(c, vr.as_ptr(), 1, std::ptr::null())
            }),
            // SAFETY: as above.
            ("fmi2GetInteger", unsafe {
                (api.get_integer)(c, null_vr, 3, std::ptr::null_mut())
            }),
            // SAFETY: as above.
            ("fmi2GetString", unsafe {
                (api.get_string)(c, vr.as_ptr(), 1, std::ptr::null_mut())
            }),
        ];
        for (i, (function, raw)) in calls.into_iter().enumerate() {
            assert_eq!(
                Status::from_raw(raw),
                Status::Error,
                "{model}: call {i} {function}"
            );
            assert_logged(model, &inst.logs(), Status::Error, &[function]);
        }
        assert_still_works(model);
    }
}

#[test]
fn an_unknown_value_reference_is_an_error() {
    for model in MODELS {
        let fmu = loaded(model);
        let unknown = fmu
            .description()
            .variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap()
            + 1000;
        let inst = ready(model, "unknown-vr");
        let err = inst.get_reals(&[unknown]).unwrap_err();
        assert_eq!(err.status(), Some(Status::Error), "{model}");
        assert_logged(model, &inst.logs(), Status::Error, &[&unknown.to_string()]);
        let inst = ready(model, "unknown-vr-set");
        let err = inst.set_strings(&[unknown], &["x"]).unwrap_err();
        assert_eq!(err.status(), Some(Status::Error), "{model}");
        assert_logged(model, &inst.logs(), Status::Error, &[&unknown.to_string()]);
        assert_still_works(model);
    }
}

#[test]
fn a_type_mismatch_is_an_error() {
    for model in MODELS {
        let fmu = loaded(model);
        let md = fmu.description();
        let real = md
            .variables
            .iter()
            .find(|v| v.var_type == VarType::Real)
            .unwrap();
        let inst = ready(model, "mismatch");
        let err = inst.get_integers(&[real.value_reference]).unwrap_err();
        assert_eq!(
            err.status(),
            Some(Status::Error),
            "{model}: GetInteger on Real {}",
            real.name
        );
        assert_logged(model, &inst.logs(), Status::Error, &["fmi2GetInteger"]);
        let inst = ready(model, "mismatch-bool");
        let err = inst.get_booleans(&[real.value_reference]).unwrap_err();
        assert_eq!(
            err.status(),
            Some(Status::Error),
            "{model}: GetBoolean on Real"
        );
        let inst = ready(model, "mismatch-string");
        let err = inst
            .set_strings(&[real.value_reference], &["1.0"])
            .unwrap_err();
        assert_eq!(
            err.status(),
            Some(Status::Error),
            "{model}: SetString on Real"
        );
        if let Some(string) = md.variables.iter().find(|v| v.var_type == VarType::String) {
            let inst = ready(model, "mismatch-real-on-string");
            let err = inst.get_reals(&[string.value_reference]).unwrap_err();
            assert_eq!(
                err.status(),
                Some(Status::Error),
                "{model}: GetReal on String"
            );
        }
        assert_still_works(model);
    }
}

// ---------------------------------------------------------------- fmi2DoStep

#[test]
fn do_step_with_a_non_positive_step_is_an_error() {
    for model in MODELS {
        for h in [0.0, -0.01, f64::NAN, f64::NEG_INFINITY] {
            let inst = ready(model, "bad-h");
            assert_eq!(inst.step(0.0, h), Status::Error, "{model}: h = {h}");
            assert_logged(model, &inst.logs(), Status::Error, &["fmi2DoStep"]);
        }
        assert_still_works(model);
    }
}

#[test]
fn do_step_at_the_wrong_communication_point_is_an_error() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        let inst = ready(model, "wrong-time");
        assert_eq!(inst.step(0.0, h), Status::Ok);
        assert_eq!(
            inst.step(5.0 * h, h),
            Status::Error,
            "{model}: skipped ahead"
        );
        assert_logged(model, &inst.logs(), Status::Error, &["fmi2DoStep"]);
        let inst = ready(model, "wrong-time-back");
        assert_eq!(inst.step(0.0, h), Status::Ok);
        assert_eq!(inst.step(0.0, h), Status::Error, "{model}: repeated a step");
        // ULP-level jitter of the communication point, as fmpy produces, is fine.
        let inst = ready(model, "jitter");
        assert_eq!(inst.step(0.0, h), Status::Ok);
        let jittered = f64::from_bits(h.to_bits() + 1);
        assert_eq!(
            inst.step(jittered, h),
            Status::Ok,
            "{model}: {:#?}",
            inst.logs()
        );
        assert_still_works(model);
    }
}

// ---------------------------------------------------------------- bad values

/// NaN or ±inf never enters the model: fmi2SetReal refuses it at once with
/// fmi2Error and a logged reason naming the variable, and no output ever becomes
/// non-finite.
#[test]
fn nan_and_infinite_inputs_are_refused() {
    let mut probed = 0;
    for model in MODELS {
        let fmu = loaded(model);
        let inputs: Vec<_> = fmu
            .description()
            .variables
            .iter()
            .filter(|v| v.causality == "input" && v.var_type == VarType::Real)
            .cloned()
            .collect();
        for var in inputs {
            for (bad, word) in [
                (f64::NAN, "NaN"),
                (f64::INFINITY, "+infinity"),
                (f64::NEG_INFINITY, "-infinity"),
            ] {
                let inst = ready(model, "nan");
                let status = inst.set_real(&var.name, bad).map_err(|e| e.status());
                assert_eq!(
                    status,
                    Err(Some(Status::Error)),
                    "{model}: {} = {bad} was not refused",
                    var.name
                );
                assert_logged(
                    model,
                    &inst.logs(),
                    Status::Error,
                    &["fmi2SetReal", &var.name, word],
                );
                if let Ok(outputs) = inst.outputs() {
                    assert!(
                        non_finite(&outputs).is_empty(),
                        "{model}: {:?}",
                        non_finite(&outputs)
                    );
                }
                probed += 1;
            }
        }
        assert_still_works(model);
    }
    assert!(probed >= 3 * 8, "only {probed} input probes");
}

/// Every Real or Integer input and parameter with min/max in modelDescription.xml
/// takes its bounds and refuses a value beyond either, naming variable and range.
#[test]
fn values_outside_min_max_are_refused_naming_the_variable_and_range() {
    let mut probed = 0;
    for model in MODELS {
        let fmu = loaded(model);
        let ranged: Vec<_> = fmu
            .description()
            .variables
            .iter()
            .filter(|v| matches!(v.causality.as_str(), "input" | "parameter"))
            .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
            .filter(|v| v.min.is_some() || v.max.is_some())
            .cloned()
            .collect();
        for var in ranged {
            let set = |inst: &Instance, x: f64| match var.var_type {
                VarType::Integer => inst.set_integer(&var.name, x as i32),
                _ => inst.set_real(&var.name, x),
            };
            for (bound, outside) in [(var.min, -1.0), (var.max, 1.0)] {
                let Some(b) = bound else { continue };
                let inst = fmu.instantiate("range").unwrap();
                assert_eq!(set(&inst, b), Ok(()), "{model}: {} = {b}", var.name);
                let beyond = b + outside * b.abs().max(1.0);
                let e = set(&inst, beyond).unwrap_err();
                assert_eq!(e.status(), Some(Status::Error), "{model}: {}", var.name);
                assert_logged(
                    model,
                    &inst.logs(),
                    Status::Error,
                    &[&var.name, "outside the range"],
                );
                assert_eq!(inst.reset(), Status::Ok);
                probed += 1;
            }
        }
    }
    // The FuzzyController's five inputs, both bounds each.
    assert!(probed >= 10, "only {probed} range probes");
}

fn string_param_refused(model: &str, name: &str, value: &str, words: &[&str]) {
    let fmu = loaded(model);
    let inst = fmu.instantiate("bad-string").unwrap();
    assert_eq!(inst.setup(None, 0.0, None), Status::Ok);
    // Either SetString refuses the text, or initialization does.
    let status = match inst.set_string(name, value) {
        Err(e) => e.status().unwrap(),
        Ok(()) => match inst.enter_init() {
            Status::Ok => inst.exit_init(),
            other => other,
        },
    };
    assert_eq!(status, Status::Error, "{model}: {name} = {value:?}");
    assert_logged(
        &format!("{model} {name}={value:?}"),
        &inst.logs(),
        Status::Error,
        words,
    );
    assert_eq!(
        inst.step(0.0, 0.05),
        Status::Error,
        "{model}: stepped after refusal"
    );
    assert_still_works(model);
}

#[test]
fn a_malformed_obstacles_string_is_refused_by_set_string_itself() {
    for model in ["Robot", "DistanceSensor", "Formation"] {
        for (bad, segment) in [
            ("abuse", "segment 1"),
            ("1 2 3", "segment 1"),
            ("a b c d", "segment 1"),
            ("0 0 10 10; 5 nan 6 7", "segment 2"),
            ("1 2 3 4 5", "segment 1"),
            ("0 0 1 1;; 0 0 inf 1", "segment 3"),
        ] {
            let fmu = loaded(model);
            let inst = fmu.instantiate("bad-obstacles").unwrap();
            let before = inst
                .fmu()
                .description()
                .variable("obstacles")
                .unwrap()
                .start
                .clone();
            let e = inst.set_string("obstacles", bad).unwrap_err();
            assert_eq!(e.status(), Some(Status::Error), "{model}: {bad}");
            assert_logged(
                &format!("{model} obstacles={bad}"),
                &inst.logs(),
                Status::Error,
                &["fmi2SetString", "obstacles", segment],
            );
            // Nothing was stored (the getters still answer in state error).
            assert_eq!(inst.get_string("obstacles").ok(), before, "{model}");
        }
        assert_still_works(model);
    }
}

#[test]
fn a_malformed_fcl_rule_base_is_refused_with_its_diagnostic() {
    let broken = "FUNCTION_BLOCK broken\nVAR_INPUT\n  d : REAL;\nEND_VAR\nRULEBLOCK r\n  RULE 1 : IF d IS near THEN;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    // The language's diagnostic points at line 6, the rule without a conclusion.
    string_param_refused("Robot", "rules", broken, &["rules:6:", "then"]);
    string_param_refused("Robot", "rules", "no_such_file.fcl", &["no_such_file.fcl"]);
}

// ---------------------------------------------------------------- FMU state blobs

#[test]
fn deserializing_random_bytes_or_a_truncated_blob_is_an_error() {
    for model in MODELS {
        let fmu = loaded(model);
        let h = step_size(&fmu);
        let inst = ready(model, "blob");
        sequences::steps(&inst, 0.0, h, 5).unwrap();
        let state = inst.get_state().unwrap();
        let blob = inst.serialize(&state).unwrap();
        drop(state);
        // Deterministic pseudo-random bytes (xorshift), several lengths.
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        for len in [0usize, 1, 7, 64, blob.len(), 4096] {
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    seed ^= seed << 13;
                    seed ^= seed >> 7;
                    seed ^= seed << 17;
                    seed as u8
                })
                .collect();
            let err = inst.deserialize(&bytes).err();
            assert_eq!(
                err.and_then(|e| e.status()),
                Some(Status::Error),
                "{model}: {len} random bytes"
            );
        }
        assert_logged(
            model,
            &inst.logs(),
            Status::Error,
            &["fmi2DeSerializeFMUstate"],
        );
        for cut in [1, blob.len() / 2, blob.len() - 1] {
            let err = inst.deserialize(&blob[..cut]).err();
            assert_eq!(
                err.and_then(|e| e.status()),
                Some(Status::Error),
                "{model}: blob cut to {cut} of {}",
                blob.len()
            );
        }
        // The intact blob still deserializes.
        let inst2 = ready(model, "blob-ok");
        let restored = inst2
            .deserialize(&blob)
            .unwrap_or_else(|e| panic!("{model}: {e}"));
        inst2.set_state(&restored).unwrap();
        assert_still_works(model);
    }
}

#[test]
fn a_corrupted_fcl_resource_makes_instantiate_return_null_with_the_diagnostic() {
    let unpacked = workspace::unpack_fresh("FuzzyController", "corrupt");
    let fcl = std::fs::read_dir(&unpacked.resources)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|x| x == "fcl"))
        .expect("FuzzyController ships an .fcl resource");
    let text = std::fs::read_to_string(&fcl).unwrap();
    // Break one rule: the term is no longer declared.
    let broken = text.replacen("IS ", "IS undeclared_term_xyz OR x IS ", 1);
    assert_ne!(broken, text);
    std::fs::write(&fcl, broken).unwrap();
    let fmu = LoadedFmu::load(unpacked).unwrap();
    let err = fmu
        .instantiate("corrupt")
        .expect_err("corrupt FCL accepted");
    // The language's own diagnostic, with file, line and column.
    assert_logged(
        "FuzzyController",
        &err.logs,
        Status::Error,
        &[".fcl:", "undefined term", "undeclared_term_xyz"],
    );
    assert_still_works("FuzzyController");
}

#[test]
fn a_null_component_is_refused_by_every_function() {
    for model in MODELS {
        let fmu = loaded(model);
        let api = *fmu.library.api();
        let c = integration_tests::library::null_component();
        let vr = [0u32];
        let mut real = [0.0f64];
        let mut int = [0i32];
        let mut text: [FmiString; 1] = [std::ptr::null()];
        let mut state: FmuStatePtr = std::ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: a NULL component must be rejected before anything is dereferenced;
        // all other pointers are valid one-element buffers.
        let statuses = unsafe {
            [
                (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
                (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                (api.enter_initialization_mode)(c),
                (api.exit_initialization_mode)(c),
                (api.terminate)(c),
                (api.reset)(c),
                (api.get_real)(c, vr.as_ptr(), 1, real.as_mut_ptr()),
                (api.set_integer)(c, vr.as_ptr(), 1, int.as_ptr()),
                (api.get_string)(c, vr.as_ptr(), 1, text.as_mut_ptr()),
                (api.get_fmu_state)(c, &mut state),
                (api.serialized_fmu_state_size)(c, state, &mut size),
                (api.do_step)(c, 0.0, 0.1, 1),
                (api.get_boolean_status)(c, FMI2_TERMINATED, int.as_mut_ptr()),
                (api.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, real.as_mut_ptr()),
            ]
        };
        for (i, raw) in statuses.into_iter().enumerate() {
            assert_eq!(
                Status::from_raw(raw),
                Status::Error,
                "{model}: call {i} with NULL"
            );
        }
        assert!(state.is_null(), "{model}: a state was handed out for NULL");
        // SAFETY: fmi2FreeInstance(NULL) must be a no-op.
        unsafe { (api.free_instance)(c) };
        assert_still_works(model);
    }
}
