//! What every FMI function returns in every state of the co-simulation state machine,
//! measured through the C ABI, checked against the rules of FMI 2.0 (section 4.2.4)
//! and against the table documented in `fmu/docs/fmi2-call-states.md`.
//!
//! Regenerate the document after an intended change with
//! `BLESS=1 cargo test --release -p integration-tests --test state_table`.

mod common;
use common::*;
use integration_tests::library::Api;

/// The states reachable from outside (fatal needs an internal panic).
const STATES: [&str; 6] = [
    "instantiated",
    "initializationMode",
    "stepComplete",
    "stepFailed",
    "terminated",
    "error",
];

/// An instance driven into `state`, plus a state and a serialized blob taken on the way.
struct Probe {
    inst: Instance,
    saved: FmuStatePtr,
    blob: Vec<u8>,
}

fn drive(fmu: &std::sync::Arc<LoadedFmu>, state: &str) -> Option<Probe> {
    let inst = fmu.instantiate("probe").unwrap();
    let h = step_size(fmu);
    // A state and a blob from the instantiated state, for the FMU-state functions.
    let (saved, blob) = {
        let s = inst.get_state().unwrap();
        let blob = inst.serialize(&s).unwrap();
        let mut ptr = std::ptr::null_mut();
        // SAFETY: a valid out-pointer; this second state is freed by `Probe::drop`.
        let st = unsafe { (inst.api().get_fmu_state)(inst.component(), &mut ptr) };
        assert_eq!(Status::from_raw(st), Status::Ok);
        (ptr, blob)
    };
    let go = |s: Status| assert_eq!(s, Status::Ok, "{state}: {:#?}", inst.logs());
    match state {
        "instantiated" => {}
        "initializationMode" => {
            go(inst.setup(None, 0.0, None));
            go(inst.enter_init());
        }
        "stepComplete" | "stepFailed" | "terminated" | "error" => {
            go(inst.setup(None, 0.0, None));
            go(inst.init());
        }
        _ => unreachable!(),
    }
    match state {
        "stepFailed" => {
            // fmi2Discard from fmi2DoStep: a non-finite input. fmi2SetReal refuses
            // NaN, so the NaN comes in through a restored FMU state.
            let input = fmu
                .description()
                .with_causality("input")
                .find(|v| v.var_type == integration_tests::model_description::VarType::Real)?
                .value_reference;
            let blob = inst.serialize(&inst.get_state().unwrap()).unwrap();
            let crafted = inst.deserialize(&with_nan_value(&blob, input)).unwrap();
            go(match inst.set_state(&crafted) {
                Ok(()) => Status::Ok,
                Err(e) => e.status().unwrap_or(Status::Fatal),
            });
            drop(crafted);
            assert_eq!(inst.step(0.0, h), Status::Discard, "{:#?}", inst.logs());
        }
        "terminated" => go(inst.terminate()),
        "error" => assert_eq!(inst.step(0.0, -1.0), Status::Error),
        _ => {}
    }
    Some(Probe { inst, saved, blob })
}

/// A serialized FMU state of this library (a header line, then JSON whose `values`
/// hold each Real as `{"R": bits}`, indexed by value reference) with the value at
/// `vr` replaced by NaN.
fn with_nan_value(blob: &[u8], vr: u32) -> Vec<u8> {
    let split = blob
        .iter()
        .position(|b| *b == b'\n')
        .expect("a header line")
        + 1;
    let mut json: serde_json::Value = serde_json::from_slice(&blob[split..]).unwrap();
    let slot = &mut json["values"][vr as usize];
    assert!(slot.get("R").is_some(), "value {vr} is not a Real: {slot}");
    *slot = serde_json::json!({ "R": f64::NAN.to_bits() });
    let mut out = blob[..split].to_vec();
    out.extend(serde_json::to_vec(&json).unwrap());
    out
}

impl Drop for Probe {
    fn drop(&mut self) {
        // SAFETY: `saved` came from this instance's fmi2GetFMUstate (or was set to NULL
        // by a successful fmi2FreeFMUstate probe, which makes this a no-op).
        unsafe { (self.inst.api().free_fmu_state)(self.inst.component(), &mut self.saved) };
    }
}

/// Calls function `name` once with valid arguments; `None` for functions that return
/// no status. Typed getters and setters pass `nvr = 0`, so only the state decides.
fn call(p: &mut Probe, name: &str, h: f64) -> Option<Status> {
    let api: Api = *p.inst.api();
    let c = p.inst.component();
    let vr = [0u32];
    let mut real = [0.0f64];
    let mut int = [0i32];
    let mut ptr_out: [FmiString; 1] = [std::ptr::null()];
    let strs: [FmiString; 1] = [c"x".as_ptr()];
    let mut size = 0usize;
    let mut buf = vec![0u8; p.blob.len()];
    let mut fresh: FmuStatePtr = std::ptr::null_mut();
    let mut raw_status = 0;
    // SAFETY: every pointer is valid for the element counts passed; FMU states come
    // from this instance; the FMU may refuse each call but must not touch anything
    // beyond these buffers.
    let raw = unsafe {
        match name {
            "fmi2SetDebugLogging" => (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
            "fmi2SetupExperiment" => (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => (api.enter_initialization_mode)(c),
            "fmi2ExitInitializationMode" => (api.exit_initialization_mode)(c),
            "fmi2Terminate" => (api.terminate)(c),
            "fmi2Reset" => (api.reset)(c),
            "fmi2GetReal" => (api.get_real)(c, vr.as_ptr(), 0, real.as_mut_ptr()),
            "fmi2GetInteger" => (api.get_integer)(c, vr.as_ptr(), 0, int.as_mut_ptr()),
            "fmi2GetBoolean" => (api.get_boolean)(c, vr.as_ptr(), 0, int.as_mut_ptr()),
            "fmi2GetString" => (api.get_string)(c, vr.as_ptr(), 0, ptr_out.as_mut_ptr()),
            "fmi2SetReal" => (api.set_real)(c, vr.as_ptr(), 0, real.as_ptr()),
            "fmi2SetInteger" => (api.set_integer)(c, vr.as_ptr(), 0, int.as_ptr()),
            "fmi2SetBoolean" => (api.set_boolean)(c, vr.as_ptr(), 0, int.as_ptr()),
            "fmi2SetString" => (api.set_string)(c, vr.as_ptr(), 0, strs.as_ptr()),
            "fmi2GetFMUstate" => {
                let st = (api.get_fmu_state)(c, &mut fresh);
                (api.free_fmu_state)(c, &mut fresh);
                st
            }
            "fmi2SetFMUstate" => (api.set_fmu_state)(c, p.saved),
            "fmi2FreeFMUstate" => (api.free_fmu_state)(c, &mut p.saved),
            "fmi2SerializedFMUstateSize" => (api.serialized_fmu_state_size)(c, p.saved, &mut size),
            "fmi2SerializeFMUstate" => {
                (api.serialize_fmu_state)(c, p.saved, buf.as_mut_ptr() as *mut Byte, buf.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let st = (api.de_serialize_fmu_state)(
                    c,
                    p.blob.as_ptr() as *const Byte,
                    p.blob.len(),
                    &mut fresh,
                );
                (api.free_fmu_state)(c, &mut fresh);
                st
            }
            "fmi2GetDirectionalDerivative" => (api.get_directional_derivative)(
                c,
                vr.as_ptr(),
                1,
                vr.as_ptr(),
                1,
                real.as_ptr(),
                real.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => {
                (api.set_real_input_derivatives)(c, vr.as_ptr(), 1, [1].as_ptr(), real.as_ptr())
            }
            "fmi2GetRealOutputDerivatives" => (api.get_real_output_derivatives)(
                c,
                vr.as_ptr(),
                1,
                [1].as_ptr(),
                real.as_mut_ptr(),
            ),
            "fmi2DoStep" => (api.do_step)(c, 0.0, h, 1),
            "fmi2CancelStep" => (api.cancel_step)(c),
            "fmi2GetStatus" => (api.get_status)(c, FMI2_DO_STEP_STATUS, &mut raw_status),
            "fmi2GetRealStatus" => {
                (api.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, real.as_mut_ptr())
            }
            "fmi2GetIntegerStatus" => {
                (api.get_integer_status)(c, FMI2_DO_STEP_STATUS, int.as_mut_ptr())
            }
            "fmi2GetBooleanStatus" => {
                (api.get_boolean_status)(c, FMI2_TERMINATED, int.as_mut_ptr())
            }
            "fmi2GetStringStatus" => {
                (api.get_string_status)(c, FMI2_PENDING_STATUS, ptr_out.as_mut_ptr())
            }
            _ => return None,
        }
    };
    Some(Status::from_raw(raw))
}

/// The measured table: one row per function that takes an instance.
fn measure(model: &str) -> Vec<(String, Vec<Option<Status>>)> {
    let fmu = loaded(model);
    let h = step_size(&fmu);
    integration_tests::library::SYMBOLS
        .iter()
        .filter(|s| {
            !matches!(
                **s,
                "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"
            )
        })
        .map(|name| {
            let row = STATES
                .iter()
                .map(|state| {
                    let mut probe = drive(&fmu, state)?;
                    call(&mut probe, name, h)
                })
                .collect();
            (name.to_string(), row)
        })
        .collect()
}

fn cell(s: Option<Status>) -> String {
    match s {
        None => "n/a".into(),
        Some(Status::Ok) => "OK".into(),
        Some(other) => other.to_string().trim_start_matches("fmi2").to_string(),
    }
}

fn render(table: &[(String, Vec<Option<Status>>)]) -> String {
    let mut out = String::from(
        "# What each FMI 2.0 function returns in each state\n\n\
         Measured through the C ABI by `tests/tests/state_table.rs` (Kinematics.fmu; the\n\
         other five FMUs give the same table in every state they can reach). Each call has\n\
         valid arguments; typed getters and setters pass `nvr = 0`, so only the state\n\
         decides. fmi2SetReal refuses NaN, so `stepFailed` is reached by restoring an FMU\n\
         state whose input holds NaN (fmi2DoStep returns fmi2Discard), `error` by a step\n\
         size of -1. `fatal` is reached only by an internal panic, after\n\
         which every function but fmi2FreeInstance returns fmi2Error.\n\n\
         Functions without an instance: `fmi2GetTypesPlatform` returns `\"default\"` and\n\
         `fmi2GetVersion` returns `\"2.0\"` at any time; `fmi2Instantiate` returns NULL\n\
         (with the reason logged when a logger exists) for a wrong GUID, fmi2ModelExchange,\n\
         NULL callbacks or an unusable resource location; `fmi2FreeInstance` accepts\n\
         every state and ignores NULL.\n\n\
         A refusal is `Error` and is logged as `<function>: error: <reason>` in category\n\
         `logStatusError`. From `error`, fmi2Reset (back to `instantiated`) and\n\
         fmi2SetFMUstate (back to the saved state) recover, as FMI 2.0 allows; fmi2Terminate\n\
         does not, and its refusal says so. Unsupported capabilities (directional derivatives, input\n\
         interpolation, output derivatives, asynchronous steps) return `Error` everywhere.\n\n",
    );
    out.push_str("| Function |");
    for s in STATES {
        out.push_str(&format!(" {s} |"));
    }
    out.push_str("\n|---|");
    for _ in STATES {
        out.push_str("---|");
    }
    out.push('\n');
    for (name, row) in table {
        out.push_str(&format!("| `{name}` |"));
        for s in row {
            out.push_str(&format!(" {} |", cell(*s)));
        }
        out.push('\n');
    }
    out
}

fn at<'a>(table: &'a [(String, Vec<Option<Status>>)], name: &str) -> &'a [Option<Status>] {
    &table.iter().find(|(n, _)| n == name).unwrap().1
}

/// The allowed states of FMI 2.0's co-simulation state machine for the functions whose
/// rules leave no choice, in the order of [`STATES`].
const RULES: [(&str, [bool; 6]); 9] = [
    (
        "fmi2SetupExperiment",
        [true, false, false, false, false, false],
    ),
    (
        "fmi2EnterInitializationMode",
        [true, false, false, false, false, false],
    ),
    (
        "fmi2ExitInitializationMode",
        [false, true, false, false, false, false],
    ),
    ("fmi2DoStep", [false, false, true, false, false, false]),
    ("fmi2Terminate", [false, false, true, true, false, false]),
    ("fmi2Reset", [true, true, true, true, true, true]),
    ("fmi2GetReal", [false, true, true, true, true, true]),
    ("fmi2SetReal", [true, true, true, false, false, false]),
    ("fmi2GetFMUstate", [true, true, true, true, true, true]),
];

#[test]
fn every_function_answers_each_state_as_fmi2_requires_and_as_documented() {
    let table = measure("Kinematics");
    for (name, allowed) in RULES {
        for (i, ok) in allowed.iter().enumerate() {
            let got = at(&table, name)[i];
            if *ok {
                assert_eq!(got, Some(Status::Ok), "{name} in {}", STATES[i]);
            } else {
                assert_eq!(got, Some(Status::Error), "{name} in {}", STATES[i]);
            }
        }
    }
    // After fmi2Discard the master may ask why: fmpy calls these two.
    assert_eq!(at(&table, "fmi2GetBooleanStatus")[3], Some(Status::Ok));
    assert_eq!(at(&table, "fmi2GetRealStatus")[3], Some(Status::Ok));
    // No asynchronous steps, so fmi2CancelStep is never legal.
    assert!(at(&table, "fmi2CancelStep")
        .iter()
        .all(|s| *s == Some(Status::Error)));

    let text = render(&table);
    let doc = workspace::workspace_root().join("fmu/docs/fmi2-call-states.md");
    if std::env::var_os("BLESS").is_some() {
        std::fs::create_dir_all(doc.parent().unwrap()).unwrap();
        std::fs::write(&doc, &text).unwrap();
    }
    let written = std::fs::read_to_string(&doc).unwrap_or_default();
    assert!(
        written == text,
        "{} is stale or missing; regenerate it with \
         `BLESS=1 cargo test --release -p integration-tests --test state_table`.\n\
         Measured:\n{text}",
        doc.display()
    );

    // The state machine is written once: every model answers the same.
    for model in MODELS {
        let other = measure(model);
        for ((name, a), (_, b)) in table.iter().zip(&other) {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                if y.is_some() {
                    assert_eq!(
                        x, y,
                        "{model}: {name} in {} differs from Kinematics",
                        STATES[i]
                    );
                }
            }
        }
    }
}
