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

#[test]
fn a_nan_input_discards_the_step_and_keeps_the_time() {
    let mut k = instance("Kinematics");
    start(&mut k);
    let vl = vr(&k, "v_left");
    k.set(
        "fmi2SetReal",
        VarType::Real,
        &[vl],
        vec![Value::Real(f64::NAN)],
    )
    .unwrap();
    let r = k.do_step(0.0, 0.05);
    assert_eq!(k.finish("fmi2DoStep", r), Fmi2Status::Discard);
    assert_eq!(k.state(), State::StepFailed);
    assert_eq!(k.last_successful_time().unwrap(), 0.0);
    assert!(!k.terminated_status().unwrap());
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
    let ob = vr(&r, "obstacles");
    r.set(
        "fmi2SetString",
        VarType::String,
        &[ob],
        vec![Value::String("1 2 3".into())],
    )
    .unwrap();
    r.setup_experiment(0.0, None).unwrap();
    r.enter_initialization_mode().unwrap();
    let e = r.exit_initialization_mode().unwrap_err();
    assert!(e.msg.contains("segment 1"), "{}", e.msg);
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
