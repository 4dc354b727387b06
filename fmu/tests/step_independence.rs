//! The Robot and Formation models at several communication steps, through the
//! instance API the C ABI wraps: the controller runs at `control_period`, so any
//! multiple of it gives bit-identical results, other steps the same trajectory,
//! and `target_x`/`target_y` are inputs a master can move between steps.

use fmu::fmi2::instance::Instance;
use fmu::fmi2::logger::Logger;
use fmu::meta::{Value, VarType};
use fmu::model::Context;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use std::path::PathBuf;

fn scenario(name: &str) -> Scenario {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    Scenario::load(&root.join(format!("scenarios/{name}.toml"))).unwrap()
}

fn instance(model: &str) -> Instance {
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let info = fmu::registry::builtin(model).unwrap();
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("fmu-steps-{}-{model}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, data) in &info.resources {
        std::fs::write(dir.join(name), data).unwrap();
    }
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
    i.info()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn set(i: &mut Instance, name: &str, value: Value) {
    let ty = value.ty();
    let v = vr(i, name);
    i.set("fmi2Set", ty, &[v], vec![value]).unwrap();
}

fn get(i: &mut Instance, name: &str, ty: VarType) -> Value {
    let v = vr(i, name);
    let mut out = None;
    i.get("fmi2Get", ty, &[v], |_, x| out = Some(x.clone()))
        .unwrap();
    out.unwrap()
}

fn real(i: &mut Instance, name: &str) -> f64 {
    match get(i, name, VarType::Real) {
        Value::Real(x) => x,
        other => panic!("{name}: {other:?}"),
    }
}

fn integer(i: &mut Instance, name: &str) -> i32 {
    match get(i, name, VarType::Integer) {
        Value::Integer(x) => x,
        other => panic!("{name}: {other:?}"),
    }
}

fn boolean(i: &mut Instance, name: &str) -> bool {
    match get(i, name, VarType::Boolean) {
        Value::Boolean(x) => x,
        other => panic!("{name}: {other:?}"),
    }
}

fn obstacles(s: &Scenario) -> Value {
    Value::String(fmu::models::obstacles::format(&s.obstacles))
}

/// A Robot instance set up for `s` and initialized.
fn robot_for(s: &Scenario) -> Instance {
    let mut i = instance("Robot");
    let start = s.robots[0].start;
    set(&mut i, "x0", Value::Real(start.x));
    set(&mut i, "y0", Value::Real(start.y));
    set(&mut i, "theta0", Value::Real(start.theta));
    set(&mut i, "target_x", Value::Real(s.target[0]));
    set(&mut i, "target_y", Value::Real(s.target[1]));
    set(&mut i, "obstacles", obstacles(s));
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// Steps `i` to `stop` with communication steps of `h`, timed like fmpy
/// (`t_n = n·h`, step `t_{n+1} − t_n`).
fn run_to(i: &mut Instance, h: f64, stop: f64) {
    let mut n = 0u64;
    loop {
        let t = n as f64 * h;
        if t >= stop - 1e-9 {
            break;
        }
        let next = ((n + 1) as f64 * h).min(stop);
        i.do_step(t, next - t).unwrap();
        n += 1;
    }
}

/// Final (x, y), arrival_time, arrived, collisions of `prefix` (`""` for Robot).
type Outcome = (u64, u64, u64, bool, i32);

fn outcome(i: &mut Instance, prefix: &str) -> Outcome {
    (
        real(i, &format!("{prefix}x")).to_bits(),
        real(i, &format!("{prefix}y")).to_bits(),
        real(i, &format!("{prefix}arrival_time")).to_bits(),
        boolean(i, &format!("{prefix}arrived")),
        integer(i, &format!("{prefix}collisions")),
    )
}

#[test]
fn robot_fig15_is_bit_identical_at_every_multiple_of_the_period() {
    let s = scenario("fig15");
    let native = Simulation::new(&s, false).unwrap().run();
    let stop = 200.0;
    let mut outcomes = Vec::new();
    for h in [0.05, 0.1, 0.5, 1.0] {
        let mut i = robot_for(&s);
        run_to(&mut i, h, stop);
        let o = outcome(&mut i, "");
        assert!(o.3, "h = {h}: not arrived");
        assert_eq!(o.4, 0, "h = {h}: collisions");
        outcomes.push((h, o));
    }
    for (h, o) in &outcomes {
        assert_eq!(o, &outcomes[0].1, "h = {h} differs from h = 0.05");
    }
    // The same arrival time and final point as `wmr simulate`.
    let o = outcomes[0].1;
    assert_eq!(f64::from_bits(o.2), native.time_s);
    let want = &native.robots[0].final_pose;
    assert!((f64::from_bits(o.0) - want.x).abs() < 1e-9);
    assert!((f64::from_bits(o.1) - want.y).abs() < 1e-9);
    // A step that is no multiple: the same trajectory, within 2 cm at the end.
    let mut i = robot_for(&s);
    run_to(&mut i, 0.03, stop);
    let off = outcome(&mut i, "");
    let d = (f64::from_bits(off.0) - f64::from_bits(o.0))
        .hypot(f64::from_bits(off.1) - f64::from_bits(o.1));
    assert!(d <= 2.0, "h = 0.03: final point {d} cm off");
    assert!(off.3 && off.4 == 0);
}

#[test]
fn robot_stops_at_arrival_and_reports_the_time_before_it_as_minus_one() {
    let s = scenario("fig16");
    let mut i = robot_for(&s);
    assert_eq!(real(&mut i, "arrival_time"), -1.0);
    run_to(&mut i, 1.0, 100.0);
    assert!(boolean(&mut i, "arrived"));
    let at = real(&mut i, "arrival_time");
    assert!(at > 0.0 && at < 100.0, "{at}");
    let (x, y) = (real(&mut i, "x"), real(&mut i, "y"));
    i.do_step(100.0, 20.0).unwrap();
    assert_eq!((real(&mut i, "x"), real(&mut i, "y")), (x, y), "it moved");
    assert_eq!(real(&mut i, "v_left"), 0.0);
    assert_eq!(real(&mut i, "arrival_time"), at);
}

#[test]
fn a_period_split_by_communication_points_continues_without_new_control() {
    let s = scenario("fig16");
    let mut whole = robot_for(&s);
    let mut parts = robot_for(&s);
    whole.do_step(0.0, 0.05).unwrap();
    parts.do_step(0.0, 0.02).unwrap();
    let mid = (real(&mut parts, "x"), real(&mut parts, "y"));
    // The wheel speeds are held over the period.
    assert_eq!(
        real(&mut parts, "v_left").to_bits(),
        real(&mut whole, "v_left").to_bits()
    );
    parts.do_step(0.02, 0.03).unwrap();
    assert_eq!(
        real(&mut parts, "x").to_bits(),
        real(&mut whole, "x").to_bits()
    );
    assert_eq!(
        real(&mut parts, "y").to_bits(),
        real(&mut whole, "y").to_bits()
    );
    assert_ne!(mid, (real(&mut whole, "x"), real(&mut whole, "y")));
    // A state saved inside a period restores inside it.
    parts.do_step(0.05, 0.01).unwrap();
    let snap = parts.snapshot().unwrap();
    parts.do_step(0.06, 0.04).unwrap();
    let after = real(&mut parts, "x").to_bits();
    parts.restore(&snap).unwrap();
    parts.do_step(0.06, 0.04).unwrap();
    assert_eq!(real(&mut parts, "x").to_bits(), after);
    whole.do_step(0.05, 0.05).unwrap();
    assert_eq!(real(&mut whole, "x").to_bits(), after);
}

#[test]
fn control_period_must_be_positive_and_finite() {
    for p in [0.0, -0.05] {
        let mut i = instance("Robot");
        set(&mut i, "control_period", Value::Real(p));
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(e.msg.contains("control_period"), "{}", e.msg);
    }
}

#[test]
fn moving_the_target_between_steps_changes_the_course() {
    let s = scenario("fig16");
    let mut a = robot_for(&s);
    let mut b = robot_for(&s);
    run_to(&mut a, 0.05, 5.0);
    run_to(&mut b, 0.05, 5.0);
    assert_eq!(real(&mut a, "x").to_bits(), real(&mut b, "x").to_bits());
    set(&mut b, "target_x", Value::Real(-300.0));
    for n in 100..200 {
        let t = n as f64 * 0.05;
        a.do_step(t, 0.05).unwrap();
        b.do_step(t, 0.05).unwrap();
    }
    let (xa, xb) = (real(&mut a, "x"), real(&mut b, "x"));
    assert!(
        xb < xa - 10.0,
        "the new target is to the left: {xa} vs {xb}"
    );
    assert!(real(&mut b, "delta_d") > real(&mut a, "delta_d"));
}

/// A Formation instance with fig 19's defaults, initialized.
fn formation() -> Instance {
    let mut i = instance("Formation");
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

#[test]
fn formation_fig19_is_bit_identical_at_every_multiple_of_the_period() {
    let names: Vec<String> = fmu::registry::builtin("Formation")
        .unwrap()
        .variables
        .iter()
        .filter_map(|v| {
            v.name
                .strip_suffix(".arrival_time")
                .map(|p| format!("{p}."))
        })
        .collect();
    assert!(names.len() >= 2, "{names:?}");
    let mut outcomes = Vec::new();
    for h in [0.05, 0.1, 0.5, 1.0] {
        let mut i = formation();
        run_to(&mut i, h, 200.0);
        assert!(boolean(&mut i, "arrived"), "h = {h}: not all arrived");
        let all: Vec<Outcome> = names.iter().map(|n| outcome(&mut i, n)).collect();
        assert!(all.iter().all(|o| o.3 && o.4 == 0), "h = {h}: {all:?}");
        outcomes.push((h, all, real(&mut i, "arrival_time").to_bits()));
    }
    for (h, all, at) in &outcomes {
        assert_eq!(all, &outcomes[0].1, "h = {h} differs from h = 0.05");
        assert_eq!(at, &outcomes[0].2, "h = {h}");
    }
    let mut i = formation();
    run_to(&mut i, 0.03, 200.0);
    for (n, o) in names.iter().zip(&outcomes[0].1) {
        let off = outcome(&mut i, n);
        let d = (f64::from_bits(off.0) - f64::from_bits(o.0))
            .hypot(f64::from_bits(off.1) - f64::from_bits(o.1));
        assert!(d <= 2.0, "{n} h = 0.03: {d} cm off");
    }
}
