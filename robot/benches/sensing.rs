//! Ray casting against N random segments: brute force against the uniform grid.
//!
//! `cargo bench -p robot --bench sensing` prints ns per three-ray reading for each
//! N and index; the crossover sets `obstacles::GRID_THRESHOLD`.

use criterion::{black_box, criterion_main, BenchmarkId, Criterion};
use robot::blocks::kinematics::Pose;
use robot::blocks::sensors::SensorSet;
use robot::rng::SplitMix64;
use robot::world::geometry::Segment;
use robot::world::obstacles::{IndexKind, ObstacleMap};

fn splitmix(g: &mut SplitMix64) -> f64 {
    g.next_f64()
}

/// `n` segments of 10-60 cm at a density of about one per 60 × 60 cm.
fn field(n: usize, seed: u64) -> Vec<Segment> {
    let mut s = SplitMix64::new(seed);
    let side = 60.0 * (n as f64).sqrt();
    (0..n)
        .map(|_| {
            let (x, y) = (splitmix(&mut s) * side, splitmix(&mut s) * side);
            let a = splitmix(&mut s) * std::f64::consts::TAU;
            let l = 10.0 + 50.0 * splitmix(&mut s);
            Segment::new(x, y, x + l * a.cos(), y + l * a.sin())
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let sensors = SensorSet::default();
    let mut group = c.benchmark_group("three_rays");
    for n in [6usize, 16, 32, 48, 64, 128, 1024, 8192] {
        let segs = field(n, n as u64);
        let side = 60.0 * (n as f64).sqrt();
        let mut s = SplitMix64::new(99);
        let poses: Vec<Pose> = (0..256)
            .map(|_| {
                Pose::new(
                    splitmix(&mut s) * side,
                    splitmix(&mut s) * side,
                    splitmix(&mut s) * std::f64::consts::TAU,
                )
            })
            .collect();
        for (label, kind) in [("brute", IndexKind::BruteForce), ("grid", IndexKind::Grid)] {
            let map = ObstacleMap::with_index(segs.clone(), kind);
            let mut out = [0.0; 3];
            let mut i = 0;
            group.bench_with_input(BenchmarkId::new(label, n), &map, |b, map| {
                b.iter(|| {
                    i = (i + 1) & 255;
                    sensors.measure(map, &[], &poses[i], &mut out);
                    black_box(out[1])
                });
            });
        }
    }
    group.finish();
}

// A private module: criterion_group! makes `pub fn`s without docs, which
// missing_docs would flag at the crate root.
mod groups {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(groups::benches);
