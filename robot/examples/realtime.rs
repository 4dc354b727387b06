//! Real-time factor of fig 15: 600 s simulated at dt = 0.01 s (60,000 steps, the
//! arrival stop disabled), with the fuzzy controller and with the reactive baseline.
//!
//! `cargo run --release -p robot --example realtime [RUNS]` prints, per run, the wall
//! time and the thread's CPU time (from Linux `/proc/thread-self/schedstat`, which a
//! busy machine does not inflate the way it inflates wall time), and the factors
//! 600 s / time.

use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use std::path::Path;
use std::time::Instant;

/// This thread's CPU time in seconds, when Linux tells it.
fn cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn main() {
    let runs: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/fig15.toml");
    let mut fuzzy = Scenario::load(&path).expect("fig15.toml");
    fuzzy.dt = 0.01;
    fuzzy.t_max = 600.0;
    let mut reactive = fuzzy.clone();
    for spec in &mut reactive.robots {
        spec.config = robot::vehicle::reactive_config();
    }
    for (label, s) in [("fuzzy", &fuzzy), ("reactive", &reactive)] {
        let (wall0, cpu0) = (Instant::now(), cpu_seconds());
        let mut x = 0.0;
        for _ in 0..runs {
            let mut sim = Simulation::new(s, false).expect("builds");
            for _ in 0..60_000 {
                sim.step();
            }
            x += sim.robots[0].state.pose.x;
        }
        let wall = wall0.elapsed().as_secs_f64() / f64::from(runs);
        let cpu = cpu_seconds()
            .zip(cpu0)
            .map(|(b, a)| (b - a) / f64::from(runs));
        print!(
            "{label:9} wall {:8.2} ms per 600 s ({:7.0}x real time, {:6.0} ns/step)",
            wall * 1e3,
            600.0 / wall,
            wall / 60_000.0 * 1e9
        );
        match cpu {
            Some(c) => println!(
                "   cpu {:8.2} ms ({:7.0}x, {:6.0} ns/step)",
                c * 1e3,
                600.0 / c,
                c / 60_000.0 * 1e9
            ),
            None => println!("   cpu time not available"),
        }
        std::hint::black_box(x);
    }
}
