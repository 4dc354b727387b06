//! The paper's single-robot scenarios (figs 15-17) at the default parameters, with
//! the start heading perturbed, and at other step sizes.

use robot::blocks::kinematics::Pose;
use robot::simulation::metrics::Metrics;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use std::path::PathBuf;

fn load(name: &str) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(format!("{name}.toml"));
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn run(s: &Scenario) -> Metrics {
    Simulation::new(s, false).expect("builds").run()
}

fn assert_reached(m: &Metrics, what: &str) {
    let r = &m.robots[0];
    assert!(
        m.reached && r.collisions == 0,
        "{what}: reached={} collisions={} min clearance={:?} final={:?} t={}",
        m.reached,
        r.collisions,
        r.min_clearance_cm,
        r.final_pose,
        m.time_s
    );
}

fn check_figure(name: &str) {
    let base = load(name);
    let m = run(&base);
    assert_reached(&m, &format!("{name} at defaults"));
    assert!(m.time_s < base.t_max);
    let mut clearances = vec![m.robots[0].min_clearance_cm.unwrap()];
    // The start heading perturbed over −20°, −15°, …, +20°.
    for deg in (-20..=20).step_by(5) {
        let mut s = base.clone();
        let p = s.robots[0].start;
        s.robots[0].start = Pose::new(p.x, p.y, p.theta + f64::from(deg).to_radians());
        let m = run(&s);
        assert_reached(&m, &format!("{name} heading {deg:+}°"));
        clearances.push(m.robots[0].min_clearance_cm.unwrap());
    }
    for dt in [0.01, 0.1] {
        let mut s = base.clone();
        s.dt = dt;
        let m = run(&s);
        assert_reached(&m, &format!("{name} dt = {dt}"));
        clearances.push(m.robots[0].min_clearance_cm.unwrap());
    }
    let lo = clearances.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = clearances.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "{name}: {} runs reached without collision, min clearance {lo:.2}-{hi:.2} cm",
        clearances.len()
    );
}

#[test]
fn fig15_reaches_the_target() {
    check_figure("fig15");
}

#[test]
fn fig16_reaches_the_target() {
    check_figure("fig16");
}

#[test]
fn fig17_reaches_the_target() {
    check_figure("fig17");
}

#[test]
fn fig15_uses_the_papers_obstacles() {
    let s = load("fig15");
    let px1 = [-50.0, -100.0, -150.0, -200.0, -250.0, -300.0];
    let py1 = [100.0, 200.0, 100.0, -100.0, 200.0, 100.0];
    let px2 = [-52.0, -101.0, -151.0, -202.0, -253.0, -301.0];
    let py2 = [-160.0, -50.0, -200.0, 100.0, -100.0, -200.0];
    assert_eq!(s.obstacles.len(), 6);
    for (i, o) in s.obstacles.iter().enumerate() {
        assert_eq!(
            [o.a.x, o.a.y, o.b.x, o.b.y],
            [px1[i], py1[i], px2[i], py2[i]]
        );
    }
    assert_eq!(s.target, [-350.0, 100.0]);
    assert_eq!(load("fig16").target, [300.0, 200.0]);
    assert_eq!(load("fig16").obstacles.len(), 2);
    assert_eq!(load("fig17").target, [300.0, -200.0]);
    assert_eq!(load("fig17").obstacles.len(), 3);
}

#[test]
fn without_memory_fig15_is_not_reached() {
    // The sensor memory is what makes fig 15 work: the same rules without it
    // clip a wall end (see docs/robot.md).
    let mut s = load("fig15");
    s.robots[0].config.memory = robot::control::memory::MemoryParams::NONE;
    let m = run(&s);
    assert!(!m.reached, "expected a failure without memory: {m:?}");
}

#[test]
fn reactive_baseline_clips_wall_ends_on_the_paper_figures() {
    for name in ["fig15", "fig16", "fig17"] {
        let mut s = load(name);
        s.robots[0].config = robot::vehicle::reactive_config();
        let m = run(&s);
        assert!(m.robots[0].collisions > 0, "{name}: {m:?}");
    }
}
