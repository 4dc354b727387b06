//! Several instances per process: 8 instances on 8 threads, each with its own
//! parameters, must give exactly what each gives alone.

mod common;
use common::*;
use std::sync::{Arc, Barrier};

const THREADS: usize = 8;
const STEPS: usize = 300;

/// The start values of variant `i`: the user values with the model's knob moved by
/// `i` offsets.
fn variant(fmu: &LoadedFmu, model: &str, i: usize) -> Vec<(String, Value)> {
    let mut values = user_start_values(model);
    let (mut name, offset) = knob(model);
    if fmu.description().variable(name).is_none() {
        // Fall back to the first numeric Real parameter or input.
        name = fmu
            .description()
            .variables
            .iter()
            .find(|v| {
                v.var_type == integration_tests::model_description::VarType::Real
                    && matches!(v.causality.as_str(), "parameter" | "input")
                    && v.start.as_deref().is_some_and(|s| s.parse::<f64>().is_ok())
            })
            .map(|v| v.name.as_str())
            .unwrap_or_else(|| panic!("{model}: no Real parameter or input to vary"));
    }
    let var = fmu.description().variable(name).unwrap();
    let base: f64 = values
        .iter()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| v.as_real())
        .unwrap_or_else(|| var.start.as_deref().unwrap_or("0").parse().unwrap());
    values.retain(|(n, _)| n != name);
    values.push((name.to_owned(), Value::Real(base + offset * i as f64)));
    values
}

fn run(fmu: &Arc<LoadedFmu>, name: &str, start: &[(String, Value)]) -> Vec<Vec<(String, Value)>> {
    let inst = ready_with(fmu, name, start);
    let h = step_size(fmu);
    let out = sequences::steps(&inst, 0.0, h, STEPS).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(inst.terminate(), Status::Ok);
    out
}

#[test]
fn eight_instances_on_eight_threads_match_single_instance_runs() {
    for model in MODELS {
        let fmu = loaded(model);
        let variants: Vec<_> = (0..THREADS).map(|i| variant(&fmu, model, i)).collect();
        let alone: Vec<_> = variants
            .iter()
            .enumerate()
            .map(|(i, v)| run(&fmu, &format!("{model}-alone-{i}"), v))
            .collect();
        assert!(
            alone[0] != alone[1],
            "{model}: variants do not differ, the test proves nothing"
        );
        let barrier = Arc::new(Barrier::new(THREADS));
        let handles: Vec<_> = variants
            .into_iter()
            .enumerate()
            .map(|(i, v)| {
                let fmu = Arc::clone(&fmu);
                let barrier = Arc::clone(&barrier);
                std::thread::spawn(move || {
                    barrier.wait();
                    run(&fmu, &format!("{model}-thread-{i}"), &v)
                })
            })
            .collect();
        for (i, h) in handles.into_iter().enumerate() {
            let together = h
                .join()
                .unwrap_or_else(|_| panic!("{model}: thread {i} panicked"));
            assert_same_run(&format!("{model} thread {i}"), &together, &alone[i]);
        }
    }
}

#[test]
fn returned_strings_live_in_per_instance_buffers() {
    // fmi2GetString's result must stay valid until the next call on the *same*
    // instance, whatever other instances do in between.
    let fmu = loaded("Robot");
    let a = ready_with(
        &fmu,
        "a",
        &[("obstacles", Value::String("0 50 10 50".into()))],
    );
    let b = ready_with(
        &fmu,
        "b",
        &[("obstacles", Value::String("-5 -5 -5 90; 1 1 2 2".into()))],
    );
    let vr = [a.variable("obstacles").unwrap().value_reference];
    let api = *a.api();
    let mut pa: [FmiString; 1] = [std::ptr::null()];
    let mut pb: [FmiString; 1] = [std::ptr::null()];
    // SAFETY: one-element arrays; both components are live.
    let (sa, sb) = unsafe {
        let sa = (api.get_string)(a.component(), vr.as_ptr(), 1, pa.as_mut_ptr());
        let sb = (api.get_string)(b.component(), vr.as_ptr(), 1, pb.as_mut_ptr());
        (sa, sb)
    };
    assert_eq!(
        (Status::from_raw(sa), Status::from_raw(sb)),
        (Status::Ok, Status::Ok)
    );
    assert!(!pa[0].is_null() && !pb[0].is_null());
    // SAFETY: both strings are still valid: no further call was made on either instance.
    let (ta, tb) = unsafe {
        (
            std::ffi::CStr::from_ptr(pa[0]).to_str().unwrap().to_owned(),
            std::ffi::CStr::from_ptr(pb[0]).to_str().unwrap().to_owned(),
        )
    };
    assert_eq!(ta, "0 50 10 50");
    assert_eq!(tb, "-5 -5 -5 90; 1 1 2 2");
}
