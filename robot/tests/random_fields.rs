//! Unseen random obstacle fields: the fuzzy controller (with its sensor memory)
//! against the reactive baseline with a short memory, both with the same three rays.
//!
//! The fields are generated here from seeds that were not used while tuning the
//! rules, and written as scenario TOML (the schema other tools write) before they
//! are parsed and run.

use robot::geometry::Segment;
use robot::scenario::Scenario;
use robot::sim::Simulation;

/// SplitMix64 in [0, 1).
fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

fn segments_distance(a: &Segment, b: &Segment) -> f64 {
    let d = a.b - a.a;
    let crossing = d.norm() > 0.0
        && robot::geometry::ray_segment(a.a, d.normalize(), b).is_some_and(|t| t <= d.norm());
    if crossing {
        return 0.0;
    }
    a.distance_to(b.a)
        .min(a.distance_to(b.b))
        .min(b.distance_to(a.a))
        .min(b.distance_to(a.b))
}

/// A field of `n` walls, 60-200 cm long, across the line from the start (0, 0) to
/// a target 350-500 cm away in a random direction, tilted up to ±40° from
/// perpendicular, at least 35 cm apart and 30 cm from the start and the target.
/// The start heading is random.
fn wall_field(seed: u64, n: usize) -> String {
    let mut s = seed ^ 0xD1B5_4A32_D192_ED03;
    let bearing = uniform(&mut s) * std::f64::consts::TAU;
    let dist = 350.0 + 150.0 * uniform(&mut s);
    let target = [dist * bearing.sin(), dist * bearing.cos()];
    let (ux, uy) = (bearing.sin(), bearing.cos());
    let start = nalgebra::Point2::new(0.0, 0.0);
    let goal = nalgebra::Point2::new(target[0], target[1]);
    let mut walls: Vec<Segment> = Vec::new();
    let mut tries = 0;
    while walls.len() < n && tries < 10_000 {
        tries += 1;
        let along = (0.15 + 0.7 * uniform(&mut s)) * dist;
        let side = (uniform(&mut s) - 0.5) * 160.0;
        let (cx, cy) = (along * ux + side * uy, along * uy - side * ux);
        let a = bearing + std::f64::consts::FRAC_PI_2 + (uniform(&mut s) - 0.5) * 1.4;
        let half = 0.5 * (60.0 + 140.0 * uniform(&mut s));
        let w = Segment::new(
            cx - half * a.sin(),
            cy - half * a.cos(),
            cx + half * a.sin(),
            cy + half * a.cos(),
        );
        if w.distance_to(start) < 30.0 || w.distance_to(goal) < 30.0 {
            continue;
        }
        if walls.iter().any(|o| segments_distance(o, &w) < 35.0) {
            continue;
        }
        walls.push(w);
    }
    let obstacles: Vec<String> = walls
        .iter()
        .map(|w| format!("  [{}, {}, {}, {}],", w.a.x, w.a.y, w.b.x, w.b.y))
        .collect();
    format!(
        "name = \"walls{seed}\"\ndt = 0.05\nt_max = 600.0\ntarget = [{}, {}]\nobstacles = [\n{}\n]\n[[robots]]\nname = \"leader\"\nstart = [0.0, 0.0, {}]\n",
        target[0],
        target[1],
        obstacles.join("\n"),
        uniform(&mut s) * 360.0 - 180.0
    )
}

fn reached(scenario: &Scenario) -> bool {
    Simulation::new(scenario, false).unwrap().run().reached
}

#[test]
fn fuzzy_beats_the_reactive_baseline_on_unseen_wall_fields() {
    let (mut fuzzy, mut reactive, mut total) = (0, 0, 0);
    for seed in 1000..1080u64 {
        let text = wall_field(seed, 5);
        let s = Scenario::parse(&text, "field.toml", None).unwrap_or_else(|e| panic!("{e}"));
        let mut r = s.clone();
        for spec in &mut r.robots {
            spec.config = robot::robot::reactive_config();
        }
        total += 1;
        fuzzy += reached(&s) as u32;
        reactive += reached(&r) as u32;
    }
    println!("unseen wall fields: fuzzy {fuzzy}/{total}, reactive {reactive}/{total}");
    assert!(
        fuzzy > reactive + total / 5,
        "fuzzy {fuzzy}/{total} vs reactive {reactive}/{total}"
    );
    assert!(fuzzy * 10 >= total * 7, "fuzzy only {fuzzy}/{total}");
}

#[test]
fn generated_fields_are_valid_and_differ() {
    let a = wall_field(1, 5);
    let b = wall_field(2, 5);
    assert_ne!(a, b);
    let s = Scenario::parse(&a, "a.toml", None).unwrap();
    assert!(s.obstacles.len() >= 3, "{a}");
}
