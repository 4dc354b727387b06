//! The obstacle map: segment obstacles with ray casting and clearance queries.
//!
//! Small maps are searched by brute force. Past [`GRID_THRESHOLD`] segments a
//! uniform grid indexes them (the `sensing` criterion benchmark shows the crossover):
//! rays walk the grid cell by cell (Amanatides–Woo) and stop at the first cell that
//! lies beyond the nearest hit so far, and clearance queries search rings of cells
//! outwards. Both give exactly the brute-force answer.

use crate::world::geometry::{ray_segment, Segment};
use nalgebra::{Point2, Vector2};

/// Maps with more segments than this get a grid index in [`IndexKind::Auto`] mode.
pub const GRID_THRESHOLD: usize = 12;

/// Default grid cell size, cm (about the sensor range).
pub const DEFAULT_CELL: f64 = 30.0;

/// How an [`ObstacleMap`] searches its segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IndexKind {
    /// Brute force up to [`GRID_THRESHOLD`] segments, a grid beyond.
    #[default]
    Auto,
    /// Always test every segment.
    BruteForce,
    /// Always build a grid (cell size [`DEFAULT_CELL`]).
    Grid,
}

/// Segment obstacles plus an optional spatial index.
#[derive(Debug, Clone, Default)]
pub struct ObstacleMap {
    segments: Vec<Segment>,
    grid: Option<Grid>,
}

impl ObstacleMap {
    /// A map of `segments`, indexed per [`IndexKind::Auto`].
    pub fn new(segments: Vec<Segment>) -> Self {
        Self::with_index(segments, IndexKind::Auto)
    }

    /// A map of `segments` with the chosen index.
    pub fn with_index(segments: Vec<Segment>, kind: IndexKind) -> Self {
        let use_grid = match kind {
            IndexKind::Auto => segments.len() > GRID_THRESHOLD,
            IndexKind::BruteForce => false,
            IndexKind::Grid => !segments.is_empty(),
        };
        let grid = use_grid.then(|| Grid::build(&segments, DEFAULT_CELL));
        ObstacleMap { segments, grid }
    }

    /// The segments, in input order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Whether a grid index is in use.
    pub fn is_indexed(&self) -> bool {
        self.grid.is_some()
    }

    /// Distance along the ray `origin + t·dir` (`dir` unit) to the nearest segment,
    /// or `range` when nothing is hit closer (the sensor saturates at its range).
    pub fn cast(&self, origin: Point2<f64>, dir: Vector2<f64>, range: f64) -> f64 {
        match &self.grid {
            Some(g) => g.cast(&self.segments, origin, dir, range),
            None => self
                .segments
                .iter()
                .filter_map(|s| ray_segment(origin, dir, s))
                .fold(range, f64::min),
        }
    }

    /// Distance from `p` to the nearest segment (`f64::INFINITY` for an empty map).
    pub fn nearest_distance(&self, p: Point2<f64>) -> f64 {
        match &self.grid {
            Some(g) => g.nearest(&self.segments, p),
            None => brute_nearest(&self.segments, p),
        }
    }
}

fn brute_nearest(segments: &[Segment], p: Point2<f64>) -> f64 {
    segments
        .iter()
        .map(|s| s.distance_to(p))
        .fold(f64::INFINITY, f64::min)
}

/// A uniform grid over the segments' bounding box; each cell lists the segments that
/// come within its circumscribed circle (a conservative superset of those crossing it).
#[derive(Debug, Clone)]
struct Grid {
    origin: Point2<f64>,
    cell: f64,
    nx: usize,
    ny: usize,
    /// `starts[c]..starts[c + 1]` indexes `items` for cell `c = iy·nx + ix`.
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn build(segments: &[Segment], cell: f64) -> Grid {
        let (mut lo, mut hi) = segments[0].bounds();
        for s in segments {
            let (a, b) = s.bounds();
            lo = Point2::new(lo.x.min(a.x), lo.y.min(a.y));
            hi = Point2::new(hi.x.max(b.x), hi.y.max(b.y));
        }
        let pad = 1e-6 * (1.0 + (hi - lo).norm());
        let origin = Point2::new(lo.x - pad, lo.y - pad);
        let nx = (((hi.x + pad - origin.x) / cell).ceil() as usize).max(1);
        let ny = (((hi.y + pad - origin.y) / cell).ceil() as usize).max(1);
        let reach = cell * std::f64::consts::FRAC_1_SQRT_2 * (1.0 + 1e-9) + pad;
        let mut per_cell: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
        let mut g = Grid {
            origin,
            cell,
            nx,
            ny,
            starts: Vec::new(),
            items: Vec::new(),
        };
        for (i, s) in segments.iter().enumerate() {
            let (a, b) = s.bounds();
            let (x0, y0) = g.cell_of(Point2::new(a.x - reach, a.y - reach));
            let (x1, y1) = g.cell_of(Point2::new(b.x + reach, b.y + reach));
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let c = Point2::new(
                        origin.x + (ix as f64 + 0.5) * cell,
                        origin.y + (iy as f64 + 0.5) * cell,
                    );
                    if s.distance_to(c) <= reach {
                        per_cell[iy * nx + ix].push(i as u32);
                    }
                }
            }
        }
        g.starts.push(0);
        for list in per_cell {
            g.items.extend(list);
            g.starts.push(g.items.len() as u32);
        }
        g
    }

    /// The cell containing `p`, clamped into the grid.
    fn cell_of(&self, p: Point2<f64>) -> (usize, usize) {
        let fx = ((p.x - self.origin.x) / self.cell).floor();
        let fy = ((p.y - self.origin.y) / self.cell).floor();
        (
            fx.clamp(0.0, (self.nx - 1) as f64) as usize,
            fy.clamp(0.0, (self.ny - 1) as f64) as usize,
        )
    }

    fn cell_items(&self, ix: usize, iy: usize) -> &[u32] {
        let c = iy * self.nx + ix;
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }

    fn cast(&self, segs: &[Segment], origin: Point2<f64>, dir: Vector2<f64>, range: f64) -> f64 {
        // Clip [0, range] to the grid box (slab method).
        let size = Vector2::new(self.nx as f64 * self.cell, self.ny as f64 * self.cell);
        let (mut t0, mut t1) = (0.0f64, range);
        for k in 0..2 {
            let (o, d, lo, hi) = (origin[k], dir[k], self.origin[k], self.origin[k] + size[k]);
            if d == 0.0 {
                if o < lo || o > hi {
                    return range;
                }
            } else {
                let (a, b) = ((lo - o) / d, (hi - o) / d);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0 > t1 {
            return range;
        }
        let entry = origin + dir * t0;
        let (mut ix, mut iy) = self.cell_of(entry);
        let step_x: isize = if dir.x > 0.0 { 1 } else { -1 };
        let step_y: isize = if dir.y > 0.0 { 1 } else { -1 };
        let next_boundary = |i: usize, step: isize, o: f64, d: f64, base: f64| -> (f64, f64) {
            if d == 0.0 {
                return (f64::INFINITY, f64::INFINITY);
            }
            let edge = base + (i as f64 + if step > 0 { 1.0 } else { 0.0 }) * self.cell;
            ((edge - o) / d, self.cell / d.abs())
        };
        let (mut tx, dtx) = next_boundary(ix, step_x, origin.x, dir.x, self.origin.x);
        let (mut ty, dty) = next_boundary(iy, step_y, origin.y, dir.y, self.origin.y);
        let mut best = range;
        loop {
            for &i in self.cell_items(ix, iy) {
                if let Some(t) = ray_segment(origin, dir, &segs[i as usize]) {
                    best = best.min(t);
                }
            }
            let t_exit = tx.min(ty);
            if best <= t_exit || t_exit > t1 {
                return best;
            }
            if tx <= ty {
                let n = ix as isize + step_x;
                if n < 0 || n >= self.nx as isize {
                    return best;
                }
                ix = n as usize;
                tx += dtx;
            } else {
                let n = iy as isize + step_y;
                if n < 0 || n >= self.ny as isize {
                    return best;
                }
                iy = n as usize;
                ty += dty;
            }
        }
    }

    fn nearest(&self, segs: &[Segment], p: Point2<f64>) -> f64 {
        let inside = p.x >= self.origin.x
            && p.y >= self.origin.y
            && p.x < self.origin.x + self.nx as f64 * self.cell
            && p.y < self.origin.y + self.ny as f64 * self.cell;
        if !inside {
            return brute_nearest(segs, p);
        }
        let (cx, cy) = self.cell_of(p);
        let mut best = f64::INFINITY;
        let max_ring = self.nx.max(self.ny);
        for ring in 0..=max_ring {
            // Everything in ring k + 1 or beyond is at least k·cell away from p.
            if ring > 0 && best <= (ring - 1) as f64 * self.cell {
                break;
            }
            let (x0, x1) = (cx as isize - ring as isize, cx as isize + ring as isize);
            let (y0, y1) = (cy as isize - ring as isize, cy as isize + ring as isize);
            for iy in y0..=y1 {
                if iy < 0 || iy >= self.ny as isize {
                    continue;
                }
                let edge_row = iy == y0 || iy == y1;
                let mut ix = x0;
                while ix <= x1 {
                    if ix >= 0 && ix < self.nx as isize {
                        for &i in self.cell_items(ix as usize, iy as usize) {
                            best = best.min(segs[i as usize].distance_to(p));
                        }
                    }
                    ix += if edge_row || ring == 0 {
                        1
                    } else {
                        (x1 - x0).max(1)
                    };
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;
    use crate::world::geometry::heading_vector;

    /// The tests' random numbers in [0, 1).
    fn rng(g: &mut SplitMix64) -> f64 {
        g.next_f64()
    }

    fn random_segments(n: usize, seed: &mut SplitMix64) -> Vec<Segment> {
        (0..n)
            .map(|_| {
                let x = rng(seed) * 1000.0 - 500.0;
                let y = rng(seed) * 1000.0 - 500.0;
                let a = rng(seed) * std::f64::consts::TAU;
                let l = 5.0 + rng(seed) * 120.0;
                Segment::new(x, y, x + l * a.cos(), y + l * a.sin())
            })
            .collect()
    }

    #[test]
    fn grid_equals_brute_force() {
        let mut seed = SplitMix64::new(7);
        for n in [1, 5, 60, 400] {
            let segs = random_segments(n, &mut seed);
            let brute = ObstacleMap::with_index(segs.clone(), IndexKind::BruteForce);
            let grid = ObstacleMap::with_index(segs, IndexKind::Grid);
            assert!(grid.is_indexed() && !brute.is_indexed());
            for _ in 0..3000 {
                let o = Point2::new(
                    rng(&mut seed) * 1400.0 - 700.0,
                    rng(&mut seed) * 1400.0 - 700.0,
                );
                let d = heading_vector(rng(&mut seed) * std::f64::consts::TAU);
                let range = [30.0, 200.0, 2000.0][(rng(&mut seed) * 2.999) as usize];
                let (a, b) = (brute.cast(o, d, range), grid.cast(o, d, range));
                assert!((a - b).abs() < 1e-9, "ray {o:?} {d:?}: brute {a} grid {b}");
                let (a, b) = (brute.nearest_distance(o), grid.nearest_distance(o));
                assert!((a - b).abs() < 1e-9, "nearest {o:?}: brute {a} grid {b}");
            }
        }
    }

    #[test]
    fn axis_aligned_rays_through_cell_corners() {
        // Segments on grid lines and rays along them.
        let segs: Vec<Segment> = (0..60)
            .map(|i| Segment::new(i as f64 * 30.0, 0.0, i as f64 * 30.0, 60.0))
            .collect();
        let brute = ObstacleMap::with_index(segs.clone(), IndexKind::BruteForce);
        let grid = ObstacleMap::with_index(segs, IndexKind::Grid);
        for (o, deg) in [
            ((-10.0, 30.0), 90.0),
            ((15.0, 30.0), 90.0),
            ((30.0, -10.0), 0.0),
            ((0.0, 0.0), 45.0),
            ((45.0, 70.0), 180.0),
            ((2000.0, 30.0), -90.0),
        ] {
            let o = Point2::new(o.0, o.1);
            let d = heading_vector(f64::to_radians(deg));
            for range in [30.0, 100.0, 5000.0] {
                assert_eq!(brute.cast(o, d, range), grid.cast(o, d, range));
            }
        }
    }

    #[test]
    fn saturates_at_range() {
        let map = ObstacleMap::new(vec![Segment::new(-10.0, 50.0, 10.0, 50.0)]);
        let up = heading_vector(0.0);
        assert_eq!(map.cast(Point2::origin(), up, 30.0), 30.0);
        assert_eq!(map.cast(Point2::origin(), up, 60.0), 50.0);
        assert_eq!(
            ObstacleMap::default().cast(Point2::origin(), up, 30.0),
            30.0
        );
        assert_eq!(
            ObstacleMap::default().nearest_distance(Point2::origin()),
            f64::INFINITY
        );
    }
}
