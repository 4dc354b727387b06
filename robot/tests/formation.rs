//! Leader-follower formations (issue 5): the paper's cooperative scenarios (figs
//! 18-20, reconstructed obstacles for 19 and 20), the ready-made multi-robot
//! formations, a lossy link, and unseen sparse obstacle fields.

use robot::control::formation::{C2Target, DropPolicy, FormationMetrics, LinkConfig};
use robot::simulation::metrics::Metrics;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::world::geometry::Segment;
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

/// A sparse field: `n` walls 40-120 cm long across the line from the start (0, 0)
/// to a target 350-500 cm away, tilted up to ±40° from perpendicular, at least
/// 80 cm apart (room for two robots side by side) and 70 cm from the start and the
/// target (so the follower's slot is free there too). The leader starts facing the
/// target ±30°, the follower in the paper's slot. Written as scenario TOML.
fn sparse_field(seed: u64, n: usize) -> String {
    let mut r = robot::world::fields::field_rng(seed ^ 0xF0F0_1234_5678_9ABC);
    let bearing = r.next_f64() * std::f64::consts::TAU;
    let dist = 350.0 + 150.0 * r.next_f64();
    let (ux, uy) = (bearing.sin(), bearing.cos());
    let target = [dist * ux, dist * uy];
    let start = nalgebra::Point2::origin();
    let goal = nalgebra::Point2::new(target[0], target[1]);
    let mut walls: Vec<Segment> = Vec::new();
    for _ in 0..10_000 {
        if walls.len() >= n {
            break;
        }
        let along = (0.2 + 0.6 * r.next_f64()) * dist;
        let side = (r.next_f64() - 0.5) * 160.0;
        let (cx, cy) = (along * ux + side * uy, along * uy - side * ux);
        let a = bearing + std::f64::consts::FRAC_PI_2 + (r.next_f64() - 0.5) * 1.4;
        let half = 0.5 * (40.0 + 80.0 * r.next_f64());
        let (dx, dy) = (half * a.sin(), half * a.cos());
        let w = Segment::new(cx - dx, cy - dy, cx + dx, cy + dy);
        if w.distance_to(start) < 70.0 || w.distance_to(goal) < 70.0 {
            continue;
        }
        if walls
            .iter()
            .any(|o| robot::world::fields::segments_distance(o, &w) < 80.0)
        {
            continue;
        }
        walls.push(w);
    }
    let heading = bearing + (r.next_f64() - 0.5) * 60f64.to_radians();
    let slot = robot::control::formation::reference_point(
        0.0,
        0.0,
        heading,
        robot::control::formation::Offset::PAPER,
    );
    let rows: Vec<String> = walls
        .iter()
        .map(|w| format!("  [{}, {}, {}, {}],", w.a.x, w.a.y, w.b.x, w.b.y))
        .collect();
    let deg = heading.to_degrees();
    format!(
        "name = \"sparse{seed}\"\ndt = 0.05\nt_max = 400.0\ntarget = [{}, {}]\nobstacles = [\n{}\n]\n\
         [[robots]]\nname = \"leader\"\nstart = [0.0, 0.0, {deg}]\n\
         [[robots]]\nname = \"follower1\"\nfollow = \"leader\"\noffset = [50.0, 150.0]\nstart = [{}, {}, {deg}]\n",
        target[0],
        target[1],
        rows.join("\n"),
        slot[0],
        slot[1],
    )
}

/// Runs the fields of `seeds`; returns how many ended with every robot arrived
/// and no collision, and the failing seeds.
fn cross_fields(seeds: std::ops::Range<u64>, edit: impl Fn(&mut Scenario)) -> (usize, Vec<u64>) {
    let mut failed = Vec::new();
    for seed in seeds.clone() {
        let text = sparse_field(seed, 3);
        let mut s = Scenario::parse(&text, "sparse.toml", None).unwrap_or_else(|e| panic!("{e}"));
        assert!(s.obstacles.len() >= 2, "{text}");
        edit(&mut s);
        if !run(&s).reached {
            failed.push(seed);
        }
    }
    (seeds.count() - failed.len(), failed)
}

/// The three configurations over `seeds`: the leader alone, the pair with the
/// default C2 target (the leader's track), and the pair with C2 always toward the
/// slot. Prints the counts and returns the failing seeds of each.
fn compare_on(seeds: std::ops::Range<u64>) -> [Vec<u64>; 3] {
    let n = seeds.clone().count();
    let (solo, solo_failed) = cross_fields(seeds.clone(), |s| s.robots.truncate(1));
    let (track, track_failed) = cross_fields(seeds.clone(), |_| {});
    let (slot, slot_failed) = cross_fields(seeds.clone(), |s| {
        s.robots[1].follower.as_mut().unwrap().c2_target = C2Target::Slot;
    });
    println!(
        "sparse fields {seeds:?}, arrived without collision: leader alone {solo}/{n} (fails {solo_failed:?}); \
         leader + follower, C2 along the leader's track (default) {track}/{n} (fails {track_failed:?}), \
         C2 toward the slot {slot}/{n} (fails {slot_failed:?})"
    );
    assert!(slot * 10 >= n * 7, "slot: {slot}/{n}");
    [solo_failed, track_failed, slot_failed]
}

/// Seeds 31000-31039 were not used while designing the controllers or the switch
/// (development used other seeds of the same generator). With C2 toward the slot
/// the follower failed on 5 of them, which led to the track default (see
/// docs/formation.md); so these are no longer unseen, and the next test's range is
/// the check. With the default configuration both robots arrive, without
/// collision, on every one.
#[test]
fn leader_and_follower_cross_unseen_sparse_fields() {
    assert_every_field_crossed(31_000..31_040);
}

/// A second, disjoint range, not looked at while making the track the default.
/// The leader's navigation controller alone used to fail on 3 of these fields
/// (32017, 32021 and 32027: a wall end met at a shallow angle slipped between its
/// rays and the body clipped it); those failures led to the swept-corridor front of
/// `SensorParams::controller_view` and the near-target turn (rules 29-30 of
/// `rules/navigation.fcl`), so the range is no longer unseen. Now every field is
/// crossed by the leader alone and by the pair.
#[test]
fn leader_and_follower_cross_a_second_seed_range() {
    assert_every_field_crossed(32_000..32_040);
}

/// The leader alone and the pair (default configuration) both arrive, without
/// collision, on every field of `seeds`.
fn assert_every_field_crossed(seeds: std::ops::Range<u64>) {
    let [solo_failed, track_failed, _] = compare_on(seeds);
    assert!(
        solo_failed.is_empty(),
        "the leader alone fails {solo_failed:?}"
    );
    assert!(
        track_failed.is_empty(),
        "leader + follower fail on seeds {track_failed:?}"
    );
}

/// Two more ranges of 100 fields each: the pair fails only where the leader alone
/// fails, and the leader alone arrives on at least 99 of each. One failure remains
/// (34068): a wall end that points at the robot from between its front and side
/// rays, which no ray sees until the body touches it (see docs/formation.md).
#[test]
fn the_follower_adds_no_failure_on_200_more_fields() {
    for seeds in [33_000..33_100u64, 34_000..34_100] {
        let n = seeds.clone().count();
        let (solo, solo_failed) = cross_fields(seeds.clone(), |s| s.robots.truncate(1));
        let (pair, pair_failed) = cross_fields(seeds.clone(), |_| {});
        println!(
            "sparse fields {seeds:?}: leader alone {solo}/{n} (fails {solo_failed:?}), \
             leader + follower {pair}/{n} (fails {pair_failed:?})"
        );
        let added: Vec<u64> = pair_failed
            .iter()
            .copied()
            .filter(|s| !solo_failed.contains(s))
            .collect();
        assert!(added.is_empty(), "{seeds:?}: the follower adds {added:?}");
        assert!(solo >= 99, "{seeds:?}: the leader alone only {solo}/{n}");
    }
}

/// Seeds 35000-37099 (three ranges of 100) were the development set of the point
/// memory and the safety reflex: the leader alone failed on 6 of them before
/// (35001, 35016, 35036, 36058, 36070, 37082). Seeds 38000-38299 were run once,
/// after the design was fixed, as the check on fields nobody had looked at. The
/// leader alone and the pair cross every field of all six ranges.
#[test]
fn leader_and_follower_cross_600_more_fields() {
    for start in [35_000u64, 36_000, 37_000, 38_000, 38_100, 38_200] {
        let seeds = start..start + 100;
        let (solo, solo_failed) = cross_fields(seeds.clone(), |s| s.robots.truncate(1));
        let (pair, pair_failed) = cross_fields(seeds.clone(), |_| {});
        println!(
            "sparse fields {seeds:?}: leader alone {solo}/100 (fails {solo_failed:?}), \
             leader + follower {pair}/100 (fails {pair_failed:?})"
        );
        assert!(
            solo_failed.is_empty(),
            "{seeds:?}: the leader alone fails {solo_failed:?}"
        );
        assert!(
            pair_failed.is_empty(),
            "{seeds:?}: the pair fails {pair_failed:?}"
        );
    }
}

/// Any seed range, for measuring: `SPARSE_SEEDS=50000..55000 cargo test --release
/// -p robot --test formation -- --ignored --nocapture sparse_field_scan` (add
/// `SPARSE_PAIR=1` for the leader with its follower) prints the count and the
/// failing seeds.
#[test]
#[ignore = "a measuring tool: set SPARSE_SEEDS"]
fn sparse_field_scan() {
    let spec = std::env::var("SPARSE_SEEDS").unwrap_or_else(|_| "50000..51000".into());
    let (a, b) = spec.split_once("..").expect("SPARSE_SEEDS=START..END");
    let seeds = a.trim().parse::<u64>().unwrap()..b.trim().parse::<u64>().unwrap();
    let pair = std::env::var_os("SPARSE_PAIR").is_some();
    let n = seeds.clone().count();
    let (ok, failed) = cross_fields(seeds.clone(), |s| {
        if !pair {
            s.robots.truncate(1);
        }
    });
    let who = if pair {
        "leader + follower"
    } else {
        "leader alone"
    };
    println!(
        "sparse fields {seeds:?}, {who}: {ok}/{n} arrived without collision (fails {failed:?})"
    );
}

#[test]
fn the_scenarios_also_succeed_with_c2_toward_the_slot() {
    for name in ["fig19", "fig20", "wedge5", "column4", "line3"] {
        let mut s = scenario(name);
        for r in &mut s.robots {
            if let Some(f) = &mut r.follower {
                f.c2_target = C2Target::Slot;
            }
        }
        let m = run(&s);
        assert_success(&m);
        println!(
            "{name} (C2 toward the slot): RMS {:?} cm",
            m.formation_rms_cm
        );
    }
}

#[test]
fn figs_18_to_20_succeed_at_other_step_sizes() {
    for dt in [0.01, 0.1] {
        for name in ["fig18", "fig19", "fig20"] {
            let mut s = scenario(name);
            s.dt = dt;
            let m = run(&s);
            assert_success(&m);
            if name == "fig18" {
                assert!(m.formation_rms_cm.unwrap() <= 5.0, "dt {dt}: {m:?}");
            }
        }
    }
}
