//! The outputs the SSP's system reads from its blocks: PositionDirection's
//! latched `arrived` and DistanceSensor's `collisions`, driven through the
//! instance API as a master would.

use fmu::fmi2::instance::Instance;
use fmu::fmi2::logger::Logger;
use fmu::meta::{ModelInfo, Value, VarType};
use fmu::model::Context;

fn start(info: ModelInfo) -> Instance {
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    let mut i = Instance::new("t", info, Context { resource_dir: None }, logger).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn set(i: &mut Instance, pairs: &[(&str, f64)]) {
    let vrs: Vec<_> = pairs
        .iter()
        .map(|(n, _)| i.info().by_name(n).unwrap().vr)
        .collect();
    let vals = pairs.iter().map(|(_, x)| Value::Real(*x)).collect();
    i.set("fmi2SetReal", VarType::Real, &vrs, vals).unwrap();
}

fn get(i: &mut Instance, name: &str, ty: VarType) -> Value {
    let v = i.info().by_name(name).unwrap().vr;
    let func = match ty {
        VarType::Boolean => "fmi2GetBoolean",
        _ => "fmi2GetInteger",
    };
    let mut out = None;
    i.get(func, ty, &[v], |_, x| out = Some(x.clone())).unwrap();
    out.unwrap()
}

#[test]
fn position_direction_latches_arrival_within_five_cm() {
    let mut i = start(fmu::models::position_direction::info());
    set(&mut i, &[("target_x", 100.0), ("target_y", 0.0)]);
    i.do_step(0.0, 0.05).unwrap();
    assert_eq!(
        get(&mut i, "arrived", VarType::Boolean),
        Value::Boolean(false)
    );
    set(&mut i, &[("x", 96.0)]);
    i.do_step(0.05, 0.05).unwrap();
    assert_eq!(
        get(&mut i, "arrived", VarType::Boolean),
        Value::Boolean(true)
    );
    // Driving off again does not clear it, as in `wmr simulate`.
    set(&mut i, &[("x", 0.0)]);
    i.do_step(0.1, 0.05).unwrap();
    assert_eq!(
        get(&mut i, "arrived", VarType::Boolean),
        Value::Boolean(true)
    );
    // A saved state carries the latch; a reset clears it.
    let snap = i.snapshot().unwrap();
    i.reset().unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(
        get(&mut i, "arrived", VarType::Boolean),
        Value::Boolean(false)
    );
    i.restore(&snap).unwrap();
    assert_eq!(
        get(&mut i, "arrived", VarType::Boolean),
        Value::Boolean(true)
    );
}

#[test]
fn distance_sensor_counts_each_contact_once() {
    let mut info = fmu::models::distance_sensor::info();
    let obstacles = info.by_name("obstacles").unwrap().vr as usize;
    info.variables[obstacles].start = Some(Value::String("0 100 0 200".into()));
    let mut i = start(info);
    let collisions = |i: &mut Instance| get(i, "collisions", VarType::Integer);
    assert_eq!(collisions(&mut i), Value::Integer(0));
    // The body (radius 5 cm) touches the wall at 3 cm from it, twice in a row:
    // one event; away and back: a second.
    for (t, x, want) in [
        (0.0, 3.0, 1),
        (0.05, 2.0, 1),
        (0.1, 20.0, 1),
        (0.15, -4.0, 2),
    ] {
        set(&mut i, &[("x", x), ("y", 150.0)]);
        i.do_step(t, 0.05).unwrap();
        assert_eq!(collisions(&mut i), Value::Integer(want), "at x = {x}");
    }
}
