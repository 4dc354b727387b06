//! One robot step on fig 15: sensors, memory, P&D, fuzzy inference, kinematics.
//!
//! `cargo bench -p robot --bench step` reports, on the states of a real fig 15 run:
//! * `robot_step`: one full `Robot::step`;
//! * `fuzzy_only`: the fuzzy controller alone on the same inputs (its share of a step);
//! * `fig15_600s_dt0.01`: 60,000 simulation steps (600 s at dt = 0.01 s) with the
//!   arrival stop disabled; 600 s divided by this time is the real-time factor.

use criterion::{black_box, criterion_main, Criterion};
use robot::control::fuzzy::{FuzzyNavigator, NAVIGATION_FCL};
use robot::control::reactive::NavInput;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::vehicle::{Robot, RobotState};
use std::path::Path;

fn fig15() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/fig15.toml");
    Scenario::load(&path).expect("fig15.toml")
}

fn bench(c: &mut Criterion) {
    let scenario = fig15();
    // Sample the states and controller inputs of a real run.
    let mut sim = Simulation::new(&scenario, false).expect("builds");
    let mut states: Vec<RobotState> = Vec::new();
    let mut inputs: Vec<NavInput> = Vec::new();
    while !sim.finished() {
        sim.step();
        if sim.steps % 7 == 0 {
            states.push(sim.robots[0].state.clone());
            inputs.push(sim.robots[0].signals.nav);
        }
    }
    let spec = &scenario.robots[0];
    let mut robot = Robot::new(spec.config.clone()).expect("robot");
    let map = sim.map.clone();
    let mut sig = robot.signals();
    let target = scenario.target;
    let mut i = 0;
    let mut state = states[0].clone();
    c.bench_function("robot_step", |b| {
        b.iter(|| {
            i = (i + 1) % states.len();
            state.clone_from(&states[i]);
            robot.step(&mut state, &map, &[], target, 0.01, &mut sig);
            black_box(state.pose.x)
        });
    });
    let mut nav = FuzzyNavigator::from_fcl(NAVIGATION_FCL, "navigation.fcl").expect("rules");
    let mut j = 0;
    c.bench_function("fuzzy_only", |b| {
        b.iter(|| {
            j = (j + 1) % inputs.len();
            black_box(nav.command(&inputs[j]))
        });
    });
    let mut s = scenario.clone();
    s.dt = 0.01;
    s.t_max = 600.0;
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    group.bench_function("fig15_600s_dt0.01", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(&s, false).expect("builds");
            for _ in 0..60_000 {
                sim.step();
            }
            black_box(sim.robots[0].state.pose.x)
        });
    });
    group.finish();
}

// A private module: criterion_group! makes `pub fn`s without docs, which
// missing_docs would flag at the crate root.
mod groups {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(groups::benches);
