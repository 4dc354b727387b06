//! The plumbing through its safe API: the state machine, set permissions,
//! discards, FMU state round trips and GUID resolution. (The C ABI itself is
//! driven by the host in `tests/` and by fmpy in `wmr/tests/fmu_python.rs`.)

use fmu::fmi2::instance::{Instance, Snapshot};
use fmu::fmi2::logger::Logger;
use fmu::fmi2::state::State;
use fmu::fmi2::types::Fmi2Status;
use fmu::meta::{Value, VarType};
use fmu::model::Context;
use std::path::PathBuf;

fn resources(info: &fmu::meta::ModelInfo, tag: &str) -> PathBuf {
    // One directory per call: tests run in parallel and must not rewrite a
    // resource another instance is reading.
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let d = std::env::temp_dir().join(format!("fmu-lifecycle-{}-{tag}-{n}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    for (n, data) in &info.resources {
        std::fs::write(d.join(n), data).unwrap();
    }
    d
}

fn instance(model: &str) -> Instance {
    let info = fmu::registry::builtin(model).unwrap();
    let dir = resources(&info, model);
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    Instance::new(
        "t",
        info,
        Context {
            resource_dir: Some(dir),
        },
        logger,
    )
    .unwrap()
}

fn vr(i: &Instance, name: &str) -> u32 {
    i.info().by_name(name).unwrap().vr
}

fn real(i: &mut Instance, name: &str) -> f64 {
    let v = vr(i, name);
    let mut out = f64::NAN;
    let r = i.get("fmi2GetReal", VarType::Real, &[v], |_, x| {
        if let Value::Real(x) = x {
            out = *x;
        }
    });
    assert_eq!(r.unwrap(), Fmi2Status::Ok);
    out
}

fn start(i: &mut Instance) {
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
}

#[test]
fn wrong_order_and_fixed_parameters_are_errors_that_move_to_error() {
    let mut k = instance("Kinematics");
    let r = k.do_step(0.0, 0.05);
    let st = k.finish("fmi2DoStep", r);
    assert_eq!(st, Fmi2Status::Error);
    assert_eq!(k.state(), State::Error);
    // Reset leaves error; then a fixed parameter may not change after initialization.
    let r = k.reset();
    assert_eq!(k.finish("fmi2Reset", r), Fmi2Status::Ok);
    start(&mut k);
    let wb = vr(&k, "wheel_base");
    let r = k.set("fmi2SetReal", VarType::Real, &[wb], vec![Value::Real(12.0)]);
    let e = r.unwrap_err();
    assert!(e.msg.contains("fixed parameter"), "{}", e.msg);
    // A type mismatch and an unknown reference are refused.
    let x = vr(&k, "x");
    assert!(k
        .get("fmi2GetInteger", VarType::Integer, &[x], |_, _| {})
        .is_err());
    assert!(k
        .get("fmi2GetReal", VarType::Real, &[999], |_, _| {})
        .is_err());
    // Terminate twice.
    assert!(k.terminate().is_ok());
    assert!(k.terminate().is_err());
}

fn set_real(i: &mut Instance, name: &str, x: f64) -> Result<Fmi2Status, String> {
    let v = vr(i, name);
    let r = i.set("fmi2SetReal", VarType::Real, &[v], vec![Value::Real(x)]);
    let ok = r.as_ref().is_ok_and(|s| *s == Fmi2Status::Ok);
    let msg = r.as_ref().err().map(|f| f.msg.clone());
    let st = i.finish("fmi2SetReal", r);
    match (ok, msg) {
        (true, _) => Ok(st),
        (false, m) => {
            assert_eq!(st, Fmi2Status::Error);
            Err(m.unwrap_or_default())
        }
    }
}

fn string(i: &mut Instance, name: &str) -> String {
    let v = vr(i, name);
    let mut out = String::new();
    i.get("fmi2GetString", VarType::String, &[v], |_, x| {
        if let Value::String(s) = x {
            out = s.clone();
        }
    })
    .unwrap();
    out
}

#[test]
fn nan_and_infinite_reals_are_refused_at_once_naming_the_variable() {
    for (bad, word) in [
        (f64::NAN, "NaN"),
        (f64::INFINITY, "+infinity"),
        (f64::NEG_INFINITY, "-infinity"),
    ] {
        let mut k = instance("Kinematics");
        start(&mut k);
        let before = real(&mut k, "v_left");
        let e = set_real(&mut k, "v_left", bad).unwrap_err();
        assert!(e.contains("v_left") && e.contains(word), "{e}");
        assert_eq!(k.state(), State::Error);
        assert_eq!(real(&mut k, "v_left").to_bits(), before.to_bits());
        // Also a parameter before initialization.
        let mut k = instance("Kinematics");
        let e = set_real(&mut k, "wheel_base", bad).unwrap_err();
        assert!(e.contains("wheel_base") && e.contains(word), "{e}");
    }
}

#[test]
fn a_refused_call_sets_none_of_its_values() {
    let mut k = instance("Kinematics");
    start(&mut k);
    let (vl, vr_) = (vr(&k, "v_left"), vr(&k, "v_right"));
    let r = k.set(
        "fmi2SetReal",
        VarType::Real,
        &[vl, vr_],
        vec![Value::Real(3.0), Value::Real(f64::NAN)],
    );
    let e = r.unwrap_err();
    assert!(
        e.msg.contains("v_right") && e.msg.contains(&format!("vr {vr_}")),
        "{}",
        e.msg
    );
    assert_eq!(real(&mut k, "v_left"), 0.0);
}

fn fuzzy_controller() -> Instance {
    let text = robot::control::fuzzy::NAVIGATION_FCL;
    let info =
        fmu::models::fuzzy_controller::info("FuzzyController", "navigation.fcl", text).unwrap();
    let dir = resources(&info, "fc-range");
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    Instance::new(
        "t",
        info,
        Context {
            resource_dir: Some(dir),
        },
        logger,
    )
    .unwrap()
}

#[test]
fn fuzzy_controller_inputs_carry_the_fcl_range_and_refuse_values_outside_it() {
    let mut c = fuzzy_controller();
    let left = c.info().by_name("left").unwrap().clone();
    assert_eq!((left.min, left.max), (Some(0.0), Some(30.0)));
    let v_left = c.info().by_name("v_left").unwrap().clone();
    assert_eq!((v_left.min, v_left.max), (Some(-5.0), Some(20.0)));
    start(&mut c);
    // The bounds themselves are allowed.
    assert_eq!(set_real(&mut c, "left", 30.0), Ok(Fmi2Status::Ok));
    assert_eq!(set_real(&mut c, "left", 0.0), Ok(Fmi2Status::Ok));
    let lowest = c.info().by_name("delta_theta").unwrap().min.unwrap();
    assert_eq!(set_real(&mut c, "delta_theta", lowest), Ok(Fmi2Status::Ok));
    let e = set_real(&mut c, "left", 30.5).unwrap_err();
    assert_eq!(
        e,
        "left cannot be set to 30.5: outside the range 0.0 .. 30.0 (vr 0); no value of this call was set"
    );
    let mut c = fuzzy_controller();
    start(&mut c);
    let e = set_real(&mut c, "delta_theta", -3.2).unwrap_err();
    assert!(e.contains("delta_theta") && e.contains("-3.2") && e.contains("-3.1416 .. 3.1416"));
    assert_eq!(c.state(), State::Error);
    assert!(!e.contains("Some("), "{e}");
}

#[test]
fn a_bad_obstacles_string_is_refused_by_set_string_with_the_segment() {
    for model in ["Robot", "DistanceSensor", "Formation"] {
        let mut r = instance(model);
        let before = r.info().by_name("obstacles").unwrap().start.clone();
        let ob = vr(&r, "obstacles");
        for (bad, words) in [
            (
                "abuse",
                &["segment 1", "\"abuse\" is not a finite number"][..],
            ),
            (
                "0 0 5 5; 1 2 3",
                &["segment 2", "has 3 numbers, expected 4"][..],
            ),
            ("0 0 5 5;; 1 2 inf 4", &["segment 3", "\"inf\""][..]),
        ] {
            let mut r = instance(model);
            let e = r
                .set(
                    "fmi2SetString",
                    VarType::String,
                    &[ob],
                    vec![Value::String(bad.into())],
                )
                .unwrap_err();
            assert_eq!(e.status, Fmi2Status::Error);
            for w in words {
                assert!(e.msg.contains(w), "{model}: {bad}: {}", e.msg);
            }
            assert!(e.msg.contains("obstacles"), "{}", e.msg);
        }
        // Good text is taken; the value read back is what was set.
        let good = "1 2 3 4; 5 6 7 8";
        assert_eq!(
            r.set(
                "fmi2SetString",
                VarType::String,
                &[ob],
                vec![Value::String(good.into())]
            )
            .unwrap(),
            Fmi2Status::Ok
        );
        r.setup_experiment(0.0, None).unwrap();
        r.enter_initialization_mode().unwrap();
        assert_eq!(string(&mut r, "obstacles"), good);
        assert_ne!(before, Some(Value::String(good.into())));
    }
}

#[test]
fn after_an_error_reset_returns_to_instantiated_and_runs_like_new() {
    let mut a = instance("Robot");
    start(&mut a);
    run(&mut a, 0, 10);
    set_real(&mut a, "target_x", f64::NAN).unwrap_err();
    assert_eq!(a.state(), State::Error);
    // fmi2Terminate is not among the calls FMI 2.0 allows in state error.
    let r = a.terminate();
    let e = r.as_ref().unwrap_err().msg.clone();
    assert!(
        e.contains("fmi2Reset") && e.contains("fmi2SetFMUstate"),
        "{e}"
    );
    assert_eq!(a.finish("fmi2Terminate", r), Fmi2Status::Error);
    assert_eq!(a.state(), State::Error);
    let r = a.reset();
    assert_eq!(a.finish("fmi2Reset", r), Fmi2Status::Ok);
    assert_eq!(a.state(), State::Instantiated);
    start(&mut a);
    let mut b = instance("Robot");
    start(&mut b);
    assert_eq!(run(&mut a, 0, 100), run(&mut b, 0, 100));
}

#[test]
fn after_an_error_set_fmu_state_restores_the_saved_state_and_its_state_machine_state() {
    let mut a = instance("Robot");
    start(&mut a);
    run(&mut a, 0, 20);
    let snap = a.snapshot().unwrap();
    let after = run(&mut a, 20, 30);
    let r = a.do_step(0.0, -1.0);
    assert_eq!(a.finish("fmi2DoStep", r), Fmi2Status::Error);
    assert_eq!(a.state(), State::Error);
    let r = a.restore(&snap);
    assert_eq!(a.finish("fmi2SetFMUstate", r), Fmi2Status::Ok);
    assert_eq!(a.state(), State::StepComplete);
    assert_eq!(run(&mut a, 20, 30), after);
    // A state saved in initialization mode comes back in initialization mode.
    let mut b = instance("Kinematics");
    b.setup_experiment(0.0, None).unwrap();
    b.enter_initialization_mode().unwrap();
    let init = b.snapshot().unwrap();
    b.exit_initialization_mode().unwrap();
    let r = b.do_step(5.0, 0.05);
    assert_eq!(b.finish("fmi2DoStep", r), Fmi2Status::Error);
    let r = b.restore(&init);
    assert_eq!(b.finish("fmi2SetFMUstate", r), Fmi2Status::Ok);
    assert_eq!(b.state(), State::InitializationMode);
    b.exit_initialization_mode().unwrap();
    b.do_step(0.0, 0.05).unwrap();
}

#[test]
fn after_fatal_nothing_but_free_instance_is_allowed() {
    let mut a = instance("Kinematics");
    start(&mut a);
    let snap = a.snapshot().unwrap();
    a.mark_fatal("fmi2DoStep", "test");
    assert_eq!(a.state(), State::Fatal);
    let r = a.reset();
    let e = r.as_ref().unwrap_err().msg.clone();
    assert!(e.contains("only fmi2FreeInstance"), "{e}");
    a.finish("fmi2Reset", r);
    let r = a.restore(&snap);
    assert!(r.is_err());
    a.finish("fmi2SetFMUstate", r);
    assert!(a
        .get("fmi2GetReal", VarType::Real, &[0], |_, _| {})
        .is_err());
    assert_eq!(a.state(), State::Fatal);
}

#[test]
fn step_size_and_communication_point_are_checked() {
    let mut k = instance("Kinematics");
    start(&mut k);
    assert!(k.do_step(0.0, 0.0).is_err());
    let mut k = instance("Kinematics");
    start(&mut k);
    assert!(k.do_step(1.0, 0.05).is_err());
    let mut k = instance("Kinematics");
    start(&mut k);
    // ULP-level jitter of the master's time is accepted.
    k.do_step(0.0, 0.1).unwrap();
    k.do_step(0.1 + 1e-16, 0.1).unwrap();
}

fn run(i: &mut Instance, from: usize, n: usize) -> Vec<(u64, u64)> {
    let h = 0.05;
    (from..from + n)
        .map(|k| {
            i.do_step(k as f64 * h, h).unwrap();
            (real(i, "x").to_bits(), real(i, "y").to_bits())
        })
        .collect()
}

#[test]
fn robot_state_round_trips_bit_for_bit_in_memory_and_serialized() {
    let mut r = instance("Robot");
    start(&mut r);
    run(&mut r, 0, 100);
    let snap = r.snapshot().unwrap();
    let bytes = snap.to_bytes().unwrap();
    let after = run(&mut r, 100, 100);
    r.restore(&snap).unwrap();
    assert_eq!(run(&mut r, 100, 100), after);
    // Serialized into a fresh instance.
    let mut fresh = instance("Robot");
    let back = Snapshot::from_bytes(&bytes).unwrap();
    fresh.validate(&back).unwrap();
    fresh.restore(&back).unwrap();
    assert_eq!(run(&mut fresh, 100, 100), after);
    // Truncated or foreign bytes are refused.
    assert!(Snapshot::from_bytes(&bytes[..bytes.len() / 2]).is_err());
    assert!(Snapshot::from_bytes(b"random bytes").is_err());
    let k = instance("Kinematics");
    assert!(
        k.validate(&back).is_err(),
        "a Robot state must not restore into Kinematics"
    );
}

#[test]
fn formation_state_round_trips_by_replay() {
    let mut f = instance("Formation");
    start(&mut f);
    let h = 0.05;
    for k in 0..50 {
        f.do_step(k as f64 * h, h).unwrap();
    }
    let snap = f.snapshot().unwrap();
    let x = |i: &mut Instance, k: usize| {
        i.do_step(k as f64 * h, h).unwrap();
        real(i, "follower[1].x").to_bits()
    };
    let after: Vec<u64> = (50..80).map(|k| x(&mut f, k)).collect();
    let mut fresh = instance("Formation");
    fresh
        .restore(&Snapshot::from_bytes(&snap.to_bytes().unwrap()).unwrap())
        .unwrap();
    let again: Vec<u64> = (50..80).map(|k| x(&mut fresh, k)).collect();
    assert_eq!(after, again);
}

#[test]
fn reset_then_rerun_equals_a_fresh_instance() {
    let mut a = instance("Robot");
    start(&mut a);
    run(&mut a, 0, 50);
    a.terminate().unwrap();
    a.reset().unwrap();
    start(&mut a);
    let mut b = instance("Robot");
    start(&mut b);
    assert_eq!(run(&mut a, 0, 60), run(&mut b, 0, 60));
}

#[test]
fn malformed_parameters_fail_initialization_with_a_reason() {
    let mut r = instance("Robot");
    let rules = vr(&r, "rules");
    r.set(
        "fmi2SetString",
        VarType::String,
        &[rules],
        vec![Value::String(
            "FUNCTION_BLOCK x VAR_INPUT a : REAL; END_VAR".into(),
        )],
    )
    .unwrap();
    r.setup_experiment(0.0, None).unwrap();
    r.enter_initialization_mode().unwrap();
    assert!(r.exit_initialization_mode().is_err());
}

#[test]
fn fuzzy_controller_is_found_from_its_resource_and_a_corrupt_one_is_refused() {
    let text = robot::control::fuzzy::NAVIGATION_FCL;
    let info =
        fmu::models::fuzzy_controller::info("FuzzyController", "navigation.fcl", text).unwrap();
    let dir = resources(&info, "fc");
    let found = fmu::registry::resolve(&info.guid(), Some(&dir)).unwrap();
    assert_eq!(found.info.guid(), info.guid());
    std::fs::write(dir.join("navigation.fcl"), &text[..text.len() / 2]).unwrap();
    let e = fmu::registry::resolve(&info.guid(), Some(&dir))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("navigation.fcl:"),
        "the FCL diagnostic must be in the message: {e}"
    );
    assert!(fmu::registry::resolve("{not-a-guid}", None).is_err());
}
