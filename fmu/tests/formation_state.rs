//! The Formation FMU's state is a snapshot of the simulation: its size does not
//! grow with simulated time, and restoring it into another instance continues
//! the run bit for bit without replaying it. (Slow in debug builds: run with
//! `--release`.)

use fmu::fmi2::instance::{Instance, Snapshot};
use fmu::fmi2::logger::Logger;
use fmu::meta::{Causality, Value, VarType};
use fmu::model::Context;

const H: f64 = 0.05;

fn formation() -> Instance {
    let info = fmu::registry::builtin("Formation").unwrap();
    // The rules are resources (`rules`, `formation_rules`), as in the packed FMU.
    let dir = std::env::temp_dir().join(format!("fmu-formation-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, data) in &info.resources {
        std::fs::write(dir.join(name), data).unwrap();
    }
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    let ctx = Context {
        resource_dir: Some(dir),
    };
    let mut i = Instance::new("t", info, ctx, logger).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// Every output's bits after each of `n` steps from step `from` on.
fn run(i: &mut Instance, from: usize, n: usize) -> Vec<Vec<u64>> {
    let outputs: Vec<(u32, VarType)> = i
        .info()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.vr, v.ty))
        .collect();
    (from..from + n)
        .map(|k| {
            i.do_step(k as f64 * H, H).unwrap();
            outputs
                .iter()
                .map(|&(vr, ty)| {
                    let mut bits = 0;
                    let func = match ty {
                        VarType::Real => "fmi2GetReal",
                        VarType::Integer => "fmi2GetInteger",
                        _ => "fmi2GetBoolean",
                    };
                    i.get(func, ty, &[vr], |_, v| {
                        bits = match v {
                            Value::Real(x) => x.to_bits(),
                            Value::Integer(n) => *n as u64,
                            Value::Boolean(b) => u64::from(*b),
                            Value::String(_) => u64::MAX,
                        }
                    })
                    .unwrap();
                    bits
                })
                .collect()
        })
        .collect()
}

fn serialized(i: &Instance) -> Vec<u8> {
    i.snapshot().unwrap().to_bytes().unwrap()
}

#[test]
fn serialized_state_does_not_grow_and_restores_bit_identically_elsewhere() {
    let mut a = formation();
    run(&mut a, 0, 200);
    let at_10 = serialized(&a);
    run(&mut a, 200, 1800);
    let at_100 = serialized(&a);
    let (s10, s100) = (at_10.len() as f64, at_100.len() as f64);
    println!("Formation state: {s10} bytes after 10 s, {s100} bytes after 100 s");
    // The snapshot holds no history; the follower's copy of the leader's track is a
    // ring of fixed capacity serialized whole, so only the numbers' digits vary.
    assert!(
        (s100 - s10).abs() <= 0.10 * s10,
        "state size {s10} B at 10 s, {s100} B at 100 s"
    );

    // Restore the 10 s state into a fresh instance and continue both from there.
    let mut b = formation();
    b.restore(&Snapshot::from_bytes(&at_10).unwrap()).unwrap();
    let mut c = formation();
    c.restore(&Snapshot::from_bytes(&at_100).unwrap()).unwrap();
    let continued_b = run(&mut b, 200, 1800);
    let mut reference = formation();
    run(&mut reference, 0, 200);
    let continued_ref = run(&mut reference, 200, 1800);
    assert_eq!(
        continued_b, continued_ref,
        "continuation after restore at 10 s"
    );
    // The restored instance reaches exactly the original's state at 100 s ...
    assert!(
        serialized(&b) == at_100,
        "state at 100 s after a restore at 10 s"
    );
    // ... and the state at 100 s continues like the instance it came from.
    assert_eq!(run(&mut c, 2000, 100), run(&mut a, 2000, 100));
}

#[test]
fn serialized_state_is_bounded_over_the_whole_run() {
    let mut a = formation();
    let mut sizes = Vec::new();
    for k in 0..12 {
        run(&mut a, k * 200, 200);
        sizes.push(serialized(&a).len());
    }
    println!("Formation state every 10 s: {sizes:?}");
    let (min, max) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
    // A log of the run would grow twelvefold from 10 s to 120 s.
    assert!(*max <= 3 * min, "{sizes:?}");
    assert!(sizes[11] <= sizes[0] * 5 / 4, "{sizes:?}");
}
