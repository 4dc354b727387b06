//! Leader-follower formations (issue 5): the paper's cooperative scenarios (figs
//! 18-20, reconstructed obstacles for 19 and 20), the ready-made multi-robot
//! formations, a lossy link, and unseen sparse obstacle fields.

use robot::formation::{DropPolicy, FormationMetrics, LinkConfig};
use robot::metrics::Metrics;
use robot::scenario::Scenario;
use robot::sim::Simulation;
use std::path::PathBuf;

fn scenario(name: &str) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(format!("{name}.toml"));
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn run(s: &Scenario) -> Metrics {
    Simulation::new(s, false).unwrap().run()
}

fn formation(m: &Metrics) -> &FormationMetrics {
    m.formation
        .as_ref()
        .expect("a scenario with followers has formation metrics")
}

/// Every robot reached its target or slot, and nothing collided.
fn assert_success(m: &Metrics) {
    for r in &m.robots {
        assert!(
            r.reached,
            "{}: robot `{}` did not reach: {m:#?}",
            m.name, r.name
        );
        assert_eq!(r.collisions, 0, "{}: robot `{}` collided", m.name, r.name);
    }
    assert!(m.reached);
    let f = formation(m);
    for fm in &f.followers {
        assert!(fm.final_error_cm <= 5.0, "{}: {fm:?}", m.name);
    }
    assert!(
        f.min_inter_robot_distance_cm.unwrap() > 10.0,
        "bodies never overlap"
    );
}

#[test]
fn fig18_keeps_the_formation_within_5_cm_rms() {
    let m = run(&scenario("fig18"));
    assert_success(&m);
    let f = formation(&m);
    let rms = m.formation_rms_cm.unwrap();
    println!(
        "fig18: formation RMS {rms:.3} cm, max {:.3} cm",
        f.max_error_cm.unwrap()
    );
    assert!(rms <= 5.0, "RMS {rms}");
    assert_eq!(f.rms_cm, Some(rms));
    assert_eq!(f.c2_fraction, 0.0, "no obstacle, so never C2");
    assert_eq!(f.regroup_time_s, None, "nothing to regroup after");
}

#[test]
fn fig19_both_robots_arrive_and_regroup() {
    let m = run(&scenario("fig19"));
    assert_success(&m);
    let f = formation(&m);
    assert!(
        f.c2_fraction > 0.1,
        "the walls force individual avoidance: {f:?}"
    );
    assert!(f.regroup_time_s.is_some(), "{f:?}");
    println!(
        "fig19: RMS {:?} cm, C2 {:.0} %, regroup {:?} s",
        f.rms_cm,
        100.0 * f.c2_fraction,
        f.regroup_time_s
    );
}

#[test]
fn fig20_both_robots_arrive_and_regroup() {
    let m = run(&scenario("fig20"));
    assert_success(&m);
    let f = formation(&m);
    assert!(f.c2_fraction > 0.1, "{f:?}");
    println!(
        "fig20: RMS {:?} cm, C2 {:.0} %, regroup {:?} s",
        f.rms_cm,
        100.0 * f.c2_fraction,
        f.regroup_time_s
    );
}

fn with_link(mut s: Scenario, link: LinkConfig) -> Scenario {
    for r in &mut s.robots {
        if let Some(f) = &mut r.follower {
            f.link = link;
        }
    }
    s
}

#[test]
fn fig19_succeeds_with_10_percent_packet_drop() {
    let ideal = run(&scenario("fig19"));
    let lossy = LinkConfig {
        drop_probability: 0.1,
        seed: 19,
        ..LinkConfig::IDEAL
    };
    let m = run(&with_link(scenario("fig19"), lossy));
    assert_success(&m);
    let f = &formation(&m).followers[0];
    let lost = f.packets_dropped as f64 / f.packets_sent as f64;
    assert!((lost - 0.1).abs() < 0.03, "lost {lost}");
    let (a, b) = (ideal.formation_rms_cm.unwrap(), m.formation_rms_cm.unwrap());
    println!(
        "fig19: formation RMS {a:.3} cm ideal, {b:.3} cm with 10 % drop ({} of {} lost)",
        f.packets_dropped, f.packets_sent
    );
    assert!(
        b < a + 1.0,
        "dead reckoning keeps the loss nearly harmless: {a} vs {b}"
    );
}

#[test]
fn extrapolation_beats_holding_under_latency() {
    let late = |on_drop| LinkConfig {
        latency_s: 0.2,
        drop_probability: 0.1,
        seed: 5,
        on_drop,
        ..LinkConfig::IDEAL
    };
    let extra = run(&with_link(scenario("fig18"), late(DropPolicy::Extrapolate)));
    let hold = run(&with_link(scenario("fig18"), late(DropPolicy::Hold)));
    assert_success(&extra);
    assert_success(&hold);
    let (e, h) = (
        extra.formation_rms_cm.unwrap(),
        hold.formation_rms_cm.unwrap(),
    );
    println!("fig18, 0.2 s latency + 10 % drop: RMS {e:.3} cm extrapolating, {h:.3} cm holding");
    assert!(e < 0.5 * h, "{e} vs {h}");
}

#[test]
fn the_five_robot_wedge_succeeds() {
    let s = scenario("wedge5");
    assert_eq!(s.robots.len(), 5);
    let m = run(&s);
    assert_success(&m);
    assert_eq!(formation(&m).followers.len(), 4);
}

#[test]
fn the_column_and_the_line_succeed() {
    let m = run(&scenario("column4"));
    assert_success(&m);
    let f = formation(&m);
    assert_eq!(
        f.followers
            .iter()
            .map(|x| x.follows.as_str())
            .collect::<Vec<_>>(),
        ["leader", "second", "third"],
        "a column: each follows the one in front"
    );
    assert_success(&run(&scenario("line3")));
}
