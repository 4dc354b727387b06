//! Plane geometry for obstacles and rays: segments, discs, ray casts and distances.
//!
//! Units are cm. A ray is `origin + t·dir` with `dir` a unit vector and `t ≥ 0`, so
//! the returned `t` is a distance. Every test is closed: a ray that passes exactly
//! through a segment endpoint hits it, and a ray that runs along a collinear segment
//! hits its nearest point.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

/// Relative tolerance for the parallel and endpoint tests.
const EPS: f64 = 1e-12;

/// A segment obstacle from `a` to `b` (cm). Serialized as `[x1, y1, x2, y2]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(from = "[f64; 4]", into = "[f64; 4]")]
pub struct Segment {
    /// First endpoint.
    pub a: Point2<f64>,
    /// Second endpoint.
    pub b: Point2<f64>,
}

impl From<[f64; 4]> for Segment {
    fn from(v: [f64; 4]) -> Self {
        Segment::new(v[0], v[1], v[2], v[3])
    }
}

impl From<Segment> for [f64; 4] {
    fn from(s: Segment) -> Self {
        [s.a.x, s.a.y, s.b.x, s.b.y]
    }
}

impl Segment {
    /// The segment `(x1, y1)–(x2, y2)`.
    pub fn new(x1: f64, y1: f64, x2: f64, y2: f64) -> Self {
        Segment {
            a: Point2::new(x1, y1),
            b: Point2::new(x2, y2),
        }
    }

    /// Length in cm.
    pub fn length(&self) -> f64 {
        (self.b - self.a).norm()
    }

    /// Distance from `p` to the closest point of the segment.
    pub fn distance_to(&self, p: Point2<f64>) -> f64 {
        let e = self.b - self.a;
        let len2 = e.norm_squared();
        if len2 == 0.0 {
            return (p - self.a).norm();
        }
        let u = ((p - self.a).dot(&e) / len2).clamp(0.0, 1.0);
        (p - (self.a + e * u)).norm()
    }

    /// Axis-aligned bounding box `(min, max)`.
    pub fn bounds(&self) -> (Point2<f64>, Point2<f64>) {
        (
            Point2::new(self.a.x.min(self.b.x), self.a.y.min(self.b.y)),
            Point2::new(self.a.x.max(self.b.x), self.a.y.max(self.b.y)),
        )
    }
}

/// A disc (another robot's body) of `radius` cm around `center`.
/// Serialized as `[x, y, radius]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(from = "[f64; 3]", into = "[f64; 3]")]
pub struct Disc {
    /// Centre.
    pub center: Point2<f64>,
    /// Radius in cm.
    pub radius: f64,
}

impl From<[f64; 3]> for Disc {
    fn from(v: [f64; 3]) -> Self {
        Disc {
            center: Point2::new(v[0], v[1]),
            radius: v[2],
        }
    }
}

impl From<Disc> for [f64; 3] {
    fn from(d: Disc) -> Self {
        [d.center.x, d.center.y, d.radius]
    }
}

/// 2-D cross product `u × v` (the z component).
#[inline]
pub fn cross(u: Vector2<f64>, v: Vector2<f64>) -> f64 {
    u.x * v.y - u.y * v.x
}

/// The unit direction of heading `theta` (rad from +y, clockwise positive): `(sin θ, cos θ)`.
#[inline]
pub fn heading_vector(theta: f64) -> Vector2<f64> {
    let (s, c) = theta.sin_cos();
    Vector2::new(s, c)
}

/// Distance along the ray `origin + t·dir` (`dir` unit, `t ≥ 0`) to the first point of
/// `seg`, or `None` when the ray misses it.
///
/// Endpoints count as hits. A segment parallel to the ray is hit only when it is
/// collinear with it, at its point nearest to the origin (0 when the origin lies on it).
/// A zero-length segment is treated as a point.
pub fn ray_segment(origin: Point2<f64>, dir: Vector2<f64>, seg: &Segment) -> Option<f64> {
    let e = seg.b - seg.a;
    let w = seg.a - origin;
    let denom = cross(dir, e);
    // A cheap size scale (max-abs norm) for the tolerances, without a square root.
    let size = e.x.abs().max(e.y.abs());
    let scale = size.max(w.x.abs()).max(w.y.abs()).max(1.0);
    if denom.abs() <= EPS * size {
        // Parallel (or a point): only a collinear segment can be hit.
        if cross(w, dir).abs() > EPS * scale * 1e3 {
            return None;
        }
        let ta = w.dot(&dir);
        let tb = (seg.b - origin).dot(&dir);
        let (lo, hi) = if ta <= tb { (ta, tb) } else { (tb, ta) };
        if hi < 0.0 {
            return None;
        }
        return Some(lo.max(0.0));
    }
    // origin + t·dir = a + u·e, solved with cross products; the tests are done on
    // the numerators so that the division happens only for a hit.
    let t_num = cross(w, e);
    let u_num = cross(w, dir);
    let (t_num, u_num, den) = if denom > 0.0 {
        (t_num, u_num, denom)
    } else {
        (-t_num, -u_num, -denom)
    };
    let tol = EPS * 1e3;
    if t_num < -tol * scale * den || u_num < -tol * den || u_num > (1.0 + tol) * den {
        return None;
    }
    Some((t_num / den).max(0.0))
}

/// Distance along the ray `origin + t·dir` (`dir` unit) to the boundary of `disc`, or
/// `None` when it misses. An origin inside the disc gives 0.
pub fn ray_disc(origin: Point2<f64>, dir: Vector2<f64>, disc: &Disc) -> Option<f64> {
    let w = disc.center - origin;
    let c = w.norm_squared() - disc.radius * disc.radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = w.dot(&dir);
    if b < 0.0 {
        return None;
    }
    let disc2 = b * b - c;
    if disc2 < 0.0 {
        return None;
    }
    Some(b - disc2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(x: f64, y: f64, deg: f64) -> (Point2<f64>, Vector2<f64>) {
        (Point2::new(x, y), heading_vector(deg.to_radians()))
    }

    fn close(a: Option<f64>, b: f64) -> bool {
        a.is_some_and(|a| (a - b).abs() < 1e-9)
    }

    #[test]
    fn perpendicular_hit_and_miss() {
        let seg = Segment::new(-10.0, 20.0, 10.0, 20.0);
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert!(close(ray_segment(o, d, &seg), 20.0));
        // Pointing away.
        let (o, d) = ray(0.0, 0.0, 180.0);
        assert_eq!(ray_segment(o, d, &seg), None);
        // Beside it.
        let (o, d) = ray(11.0, 0.0, 0.0);
        assert_eq!(ray_segment(o, d, &seg), None);
    }

    #[test]
    fn oblique_ray_hand_computed() {
        // Ray at +30° (towards +x) from the origin to the wall y = 20:
        // t = 20 / cos 30° = 23.094…, hitting x = 20·tan 30° = 11.547.
        let seg = Segment::new(0.0, 20.0, 20.0, 20.0);
        let (o, d) = ray(0.0, 0.0, 30.0);
        assert!(close(
            ray_segment(o, d, &seg),
            20.0 / 30f64.to_radians().cos()
        ));
        // The same wall cut at x = 11 is missed.
        let short = Segment::new(0.0, 20.0, 11.0, 20.0);
        assert_eq!(ray_segment(o, d, &short), None);
    }

    #[test]
    fn endpoints_are_hits() {
        // The ray passes exactly through endpoint a, then endpoint b.
        let seg = Segment::new(0.0, 10.0, 5.0, 10.0);
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert!(close(ray_segment(o, d, &seg), 10.0));
        let seg = Segment::new(-5.0, 10.0, 0.0, 10.0);
        assert!(close(ray_segment(o, d, &seg), 10.0));
        // A diagonal ray through a diagonal endpoint.
        let seg = Segment::new(10.0, 10.0, 10.0, 30.0);
        let (o, d) = ray(0.0, 0.0, 45.0);
        assert!(close(ray_segment(o, d, &seg), 200f64.sqrt()));
        // Just past the endpoint misses.
        let seg = Segment::new(10.0, 10.0 + 1e-6, 10.0, 30.0);
        assert_eq!(ray_segment(o, d, &seg), None);
    }

    #[test]
    fn parallel_not_collinear_misses() {
        let seg = Segment::new(1.0, 0.0, 1.0, 50.0);
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert_eq!(ray_segment(o, d, &seg), None);
    }

    #[test]
    fn collinear_segments() {
        let (o, d) = ray(0.0, 0.0, 0.0);
        // Ahead: nearest endpoint, in either orientation.
        assert!(close(
            ray_segment(o, d, &Segment::new(0.0, 10.0, 0.0, 20.0)),
            10.0
        ));
        assert!(close(
            ray_segment(o, d, &Segment::new(0.0, 20.0, 0.0, 10.0)),
            10.0
        ));
        // Containing the origin: 0.
        assert!(close(
            ray_segment(o, d, &Segment::new(0.0, -5.0, 0.0, 5.0)),
            0.0
        ));
        // Behind: miss.
        assert_eq!(
            ray_segment(o, d, &Segment::new(0.0, -20.0, 0.0, -10.0)),
            None
        );
        // Ending exactly at the origin: hit at 0.
        assert!(close(
            ray_segment(o, d, &Segment::new(0.0, -20.0, 0.0, 0.0)),
            0.0
        ));
    }

    #[test]
    fn point_segment() {
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert!(close(
            ray_segment(o, d, &Segment::new(0.0, 7.0, 0.0, 7.0)),
            7.0
        ));
        assert_eq!(ray_segment(o, d, &Segment::new(1.0, 7.0, 1.0, 7.0)), None);
    }

    #[test]
    fn origin_on_segment_crossing() {
        let seg = Segment::new(-5.0, 0.0, 5.0, 0.0);
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert!(close(ray_segment(o, d, &seg), 0.0));
    }

    #[test]
    fn distance_to_segment() {
        let seg = Segment::new(0.0, 0.0, 10.0, 0.0);
        assert!((seg.distance_to(Point2::new(5.0, 3.0)) - 3.0).abs() < 1e-12);
        assert!((seg.distance_to(Point2::new(13.0, 4.0)) - 5.0).abs() < 1e-12);
        assert!((seg.distance_to(Point2::new(-3.0, -4.0)) - 5.0).abs() < 1e-12);
        let p = Segment::new(1.0, 1.0, 1.0, 1.0);
        assert!((p.distance_to(Point2::new(4.0, 5.0)) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn discs() {
        let disc = Disc {
            center: Point2::new(0.0, 20.0),
            radius: 5.0,
        };
        let (o, d) = ray(0.0, 0.0, 0.0);
        assert!(close(ray_disc(o, d, &disc), 15.0));
        // Tangent: x = 5.
        let (o2, _) = ray(5.0, 0.0, 0.0);
        assert!(close(ray_disc(o2, d, &disc), 20.0));
        let (o3, _) = ray(5.1, 0.0, 0.0);
        assert_eq!(ray_disc(o3, d, &disc), None);
        let (o, d) = ray(0.0, 0.0, 180.0);
        assert_eq!(ray_disc(o, d, &disc), None);
        assert!(close(ray_disc(Point2::new(0.0, 18.0), d, &disc), 0.0));
    }

    #[test]
    fn segment_serde_is_an_array() {
        let s = Segment::new(1.0, 2.0, 3.0, 4.0);
        assert_eq!(serde_json::to_string(&s).unwrap(), "[1.0,2.0,3.0,4.0]");
        let back: Segment = serde_json::from_str("[1,2,3,4]").unwrap();
        assert_eq!(back, s);
    }
}
