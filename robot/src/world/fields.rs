//! Seeded random obstacle fields, written as scenario TOML (the schema other tools
//! write), for tests and comparisons on layouts nobody tuned for.
//!
//! * [`wall_field`]: a few long walls across the way, like the paper's figures;
//! * [`clutter_field`]: many short segments scattered around the way.
//!
//! Both start the robot at (0, 0) with a random heading and put the target 300-500 cm
//! away in a random direction, keep obstacles 25-30 cm from the start and the target,
//! and keep gaps between obstacles wide enough for a 10 cm robot.

use crate::rng::SplitMix64;
use crate::world::geometry::{ray_segment, Segment};
use nalgebra::Point2;

/// The generator of a field of seed `seed` (the crate's one [`SplitMix64`], its
/// seed mixed so that nearby seeds give unrelated fields).
pub fn field_rng(seed: u64) -> SplitMix64 {
    SplitMix64::new(seed ^ 0xD1B5_4A32_D192_ED03)
}

/// Distance between two segments (0 when they cross).
pub fn segments_distance(a: &Segment, b: &Segment) -> f64 {
    let d = a.b - a.a;
    let crossing =
        d.norm() > 0.0 && ray_segment(a.a, d.normalize(), b).is_some_and(|t| t <= d.norm());
    if crossing {
        return 0.0;
    }
    a.distance_to(b.a)
        .min(a.distance_to(b.b))
        .min(b.distance_to(a.a))
        .min(b.distance_to(a.b))
}

fn to_toml(name: &str, target: [f64; 2], obstacles: &[Segment], heading_deg: f64) -> String {
    let rows: Vec<String> = obstacles
        .iter()
        .map(|w| format!("  [{}, {}, {}, {}],", w.a.x, w.a.y, w.b.x, w.b.y))
        .collect();
    format!(
        "name = \"{name}\"\ndt = 0.05\nt_max = 600.0\ntarget = [{}, {}]\nobstacles = [\n{}\n]\n\n[[robots]]\nname = \"leader\"\nstart = [0.0, 0.0, {heading_deg}]\n",
        target[0],
        target[1],
        rows.join("\n")
    )
}

/// Up to `n` walls, 60-200 cm long, across the line from the start to a target
/// 350-500 cm away, tilted up to ±40° from perpendicular to it, at least 35 cm apart.
pub fn wall_field(seed: u64, n: usize) -> String {
    let mut r = field_rng(seed);
    let bearing = r.next_f64() * std::f64::consts::TAU;
    let dist = 350.0 + 150.0 * r.next_f64();
    let (ux, uy) = (bearing.sin(), bearing.cos());
    let target = [dist * ux, dist * uy];
    let (start, goal) = (Point2::origin(), Point2::new(target[0], target[1]));
    let mut walls: Vec<Segment> = Vec::new();
    for _ in 0..10_000 {
        if walls.len() >= n {
            break;
        }
        let along = (0.15 + 0.7 * r.next_f64()) * dist;
        let side = (r.next_f64() - 0.5) * 160.0;
        let (cx, cy) = (along * ux + side * uy, along * uy - side * ux);
        let a = bearing + std::f64::consts::FRAC_PI_2 + (r.next_f64() - 0.5) * 1.4;
        let half = 0.5 * (60.0 + 140.0 * r.next_f64());
        let (dx, dy) = (half * a.sin(), half * a.cos());
        let w = Segment::new(cx - dx, cy - dy, cx + dx, cy + dy);
        if w.distance_to(start) < 30.0 || w.distance_to(goal) < 30.0 {
            continue;
        }
        if walls.iter().any(|o| segments_distance(o, &w) < 35.0) {
            continue;
        }
        walls.push(w);
    }
    let heading = r.next_f64() * 360.0 - 180.0;
    to_toml(&format!("walls{seed}"), target, &walls, heading)
}

/// Up to `n` segments, 20-100 cm long, in any direction, within 150 cm of the line
/// from the start to a target 300-450 cm away, at least 25 cm apart.
pub fn clutter_field(seed: u64, n: usize) -> String {
    let mut r = field_rng(seed.wrapping_add(0x5EED));
    let bearing = r.next_f64() * std::f64::consts::TAU;
    let dist = 300.0 + 150.0 * r.next_f64();
    let (ux, uy) = (bearing.sin(), bearing.cos());
    let target = [dist * ux, dist * uy];
    let (start, goal) = (Point2::origin(), Point2::new(target[0], target[1]));
    let mut segs: Vec<Segment> = Vec::new();
    for _ in 0..10_000 {
        if segs.len() >= n {
            break;
        }
        let along = r.next_f64() * dist;
        let side = (r.next_f64() - 0.5) * 300.0;
        let (cx, cy) = (along * ux + side * uy, along * uy - side * ux);
        let a = r.next_f64() * std::f64::consts::PI;
        let half = 0.5 * (20.0 + 80.0 * r.next_f64());
        let (dx, dy) = (half * a.cos(), half * a.sin());
        let s = Segment::new(cx - dx, cy - dy, cx + dx, cy + dy);
        if s.distance_to(start) < 25.0 || s.distance_to(goal) < 25.0 {
            continue;
        }
        if segs.iter().any(|o| segments_distance(o, &s) < 25.0) {
            continue;
        }
        segs.push(s);
    }
    let heading = r.next_f64() * 360.0 - 180.0;
    to_toml(&format!("clutter{seed}"), target, &segs, heading)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::scenario::Scenario;

    #[test]
    fn fields_parse_and_respect_their_gaps() {
        for seed in 0..20 {
            for text in [wall_field(seed, 5), clutter_field(seed, 20)] {
                let s = Scenario::parse(&text, "f.toml", None).unwrap_or_else(|e| panic!("{e}"));
                assert!(!s.obstacles.is_empty(), "{text}");
                for (i, a) in s.obstacles.iter().enumerate() {
                    for b in &s.obstacles[i + 1..] {
                        assert!(segments_distance(a, b) >= 25.0 - 1e-9);
                    }
                    assert!(a.distance_to(Point2::origin()) >= 25.0);
                }
            }
        }
        assert_ne!(wall_field(1, 5), wall_field(2, 5));
        assert_eq!(wall_field(3, 5), wall_field(3, 5));
    }

    #[test]
    fn segment_distance() {
        let a = Segment::new(0.0, 0.0, 10.0, 0.0);
        assert_eq!(
            segments_distance(&a, &Segment::new(5.0, -1.0, 5.0, 1.0)),
            0.0
        );
        assert_eq!(
            segments_distance(&a, &Segment::new(13.0, 4.0, 20.0, 4.0)),
            5.0
        );
    }
}
