//! The Distance Sensor block (paper §3): rays from the robot's centre.
//!
//! Ray `i` points at `θ + angle_i` along `(sin φ, cos φ)`, so a negative angle looks
//! left and a positive one right (the default is −30°, 0, +30°: e1 left, e2 front,
//! e3 right). Each reading is the distance from the robot's centre to the nearest
//! segment or disc on the ray, saturated at the range (30 cm by default), as the
//! paper's MinMax and saturation blocks do.

use crate::blocks::kinematics::Pose;
use crate::error::ParamError;
use crate::world::geometry::{heading_vector, ray_disc, Disc};
use crate::world::obstacles::ObstacleMap;
use serde::{Deserialize, Serialize};

/// Lateral margin beyond the body radius, cm: a side ray's point closer than
/// `radius + CORRIDOR_MARGIN` to the line of travel lies in the body's swept
/// corridor, so [`SensorSet::controller_view`] reports it as ahead.
pub const CORRIDOR_MARGIN: f64 = 3.0;

/// The paper's ray angles, degrees: left, front, right.
pub const PAPER_ANGLES_DEG: [f64; 3] = [-30.0, 0.0, 30.0];

/// The paper's ray range, cm.
pub const PAPER_RANGE: f64 = 30.0;

/// One distance sensor: a ray from the robot's centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ray {
    /// Angle relative to the heading, degrees (negative = left).
    pub angle_deg: f64,
    /// Range in cm; a ray that hits nothing closer reads exactly this.
    pub range: f64,
}

/// The robot's distance sensors: N rays, each with its angle and range. Readings
/// are slices with one entry per ray, in this order. The default is the paper's
/// set ([`PAPER_ANGLES_DEG`] at [`PAPER_RANGE`]).
///
/// It serializes as its list of rays; what every step needs of them (the reach,
/// each angle's sine and cosine) is computed once, when the rays are set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "Vec<Ray>", into = "Vec<Ray>")]
pub struct SensorSet {
    rays: Vec<Ray>,
    /// [`Self::reach`], kept.
    reach: f64,
    /// Each ray's `(sin, cos)` of its angle, for [`Self::controller_view`].
    sin_cos: Vec<(f64, f64)>,
}

impl Default for SensorSet {
    fn default() -> Self {
        SensorSet::paper(PAPER_RANGE)
    }
}

impl From<Vec<Ray>> for SensorSet {
    fn from(rays: Vec<Ray>) -> Self {
        SensorSet::new(rays)
    }
}

impl From<SensorSet> for Vec<Ray> {
    fn from(s: SensorSet) -> Self {
        s.rays
    }
}

impl SensorSet {
    /// A set of `rays` (check it with [`Self::validate`]).
    pub fn new(rays: Vec<Ray>) -> SensorSet {
        let reach = rays.iter().map(|r| r.range).fold(0.0, f64::max);
        let sin_cos = rays
            .iter()
            .map(|r| r.angle_deg.to_radians().sin_cos())
            .collect();
        SensorSet {
            rays,
            reach,
            sin_cos,
        }
    }

    /// Rays at `angles_deg`, all of range `range` cm.
    pub fn uniform(angles_deg: &[f64], range: f64) -> SensorSet {
        let rays = angles_deg
            .iter()
            .map(|&angle_deg| Ray { angle_deg, range })
            .collect();
        SensorSet::new(rays)
    }

    /// The paper's three rays with range `range` cm.
    pub fn paper(range: f64) -> SensorSet {
        SensorSet::uniform(&PAPER_ANGLES_DEG, range)
    }

    /// The rays.
    pub fn rays(&self) -> &[Ray] {
        &self.rays
    }

    /// The longest range, cm (0 without rays): what a side without rays reads in
    /// [`Self::group`], and the scale of the controllers' distances.
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// Gives every ray range `range` cm.
    pub fn set_range(&mut self, range: f64) {
        let mut rays = std::mem::take(&mut self.rays);
        for r in &mut rays {
            r.range = range;
        }
        *self = SensorSet::new(rays);
    }

    /// Replaces the rays by rays at `angles_deg` with this set's [`Self::reach`].
    pub fn set_angles(&mut self, angles_deg: &[f64]) {
        *self = SensorSet::uniform(angles_deg, self.reach());
    }

    /// Checks that there are rays, with finite angles and positive finite ranges.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.rays.is_empty() {
            return Err(ParamError::NoRays);
        }
        if let Some(r) = self
            .rays
            .iter()
            .find(|r| !(r.range.is_finite() && r.range > 0.0))
        {
            return Err(ParamError::out_of_range(
                "sensor range",
                "positive and finite",
                r.range,
            ));
        }
        if let Some(r) = self.rays.iter().find(|r| !r.angle_deg.is_finite()) {
            return Err(ParamError::NonFiniteAngle(r.angle_deg));
        }
        Ok(())
    }

    /// Number of rays.
    pub fn count(&self) -> usize {
        self.rays.len()
    }

    /// Measures every ray at `pose`, against `map` and the `discs` (other robots),
    /// writing one reading per ray into `out` (which must have [`Self::count`] entries).
    pub fn measure(&self, map: &ObstacleMap, discs: &[Disc], pose: &Pose, out: &mut [f64]) {
        let origin = pose.position();
        for (reading, ray) in out.iter_mut().zip(&self.rays) {
            let dir = heading_vector(pose.theta + ray.angle_deg.to_radians());
            let mut d = map.cast(origin, dir, ray.range);
            for disc in discs {
                if let Some(t) = ray_disc(origin, dir, disc) {
                    d = d.min(t);
                }
            }
            *reading = d;
        }
    }

    /// Groups per-ray readings into the controller's (left, front, right): the
    /// minimum over rays with negative, zero and positive angle; a group without rays
    /// reads the [`Self::reach`]. For the default three rays this is just (e1, e2, e3):
    /// the paper's readings, which the controllers take.
    pub fn group(&self, readings: &[f64]) -> [f64; 3] {
        let mut g = [self.reach(); 3];
        for (r, a) in readings.iter().zip(self.rays.iter().map(|r| &r.angle_deg)) {
            let k = if *a < -1e-9 {
                0
            } else if *a > 1e-9 {
                2
            } else {
                1
            };
            g[k] = g[k].min(*r);
        }
        g
    }
}

impl SensorSet {
    /// The controller's (left, front, right) from per-ray readings (after the sensor
    /// memory) for a body of `radius` cm: [`Self::group`], except that a ray at angle
    /// `a` (|a| < 90°) reading `m` with `m·|sin a| < radius + CORRIDOR_MARGIN` sees a
    /// point inside the body's swept corridor, so the front is lowered to that
    /// point's distance ahead, `m·cos a`. Without this, a wall end met at a shallow
    /// angle is only "close on one side" and the robot bends away too gently: it
    /// clips the end after the end slips between the rays.
    pub fn controller_view(&self, readings: &[f64], radius: f64) -> [f64; 3] {
        let mut g = self.group(readings);
        let corridor = radius + CORRIDOR_MARGIN;
        for (m, &(sin, cos)) in readings.iter().zip(&self.sin_cos) {
            if cos > 1e-9 && m * sin.abs() < corridor {
                g[1] = g[1].min(m * cos);
            }
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::geometry::Segment;
    use nalgebra::Point2;

    fn read(segs: Vec<Segment>, pose: Pose) -> Vec<f64> {
        let p = SensorSet::default();
        let map = ObstacleMap::new(segs);
        let mut out = vec![0.0; 3];
        p.measure(&map, &[], &pose, &mut out);
        out
    }

    fn near(a: &[f64], b: &[f64]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn wall_ahead_hand_computed() {
        // Wall y = 20 across the path: front 20, sides 20/cos 30° = 23.094.
        let r = read(vec![Segment::new(-50.0, 20.0, 50.0, 20.0)], Pose::default());
        let side = 20.0 / 30f64.to_radians().cos();
        assert!(near(&r, &[side, 20.0, side]), "{r:?}");
        // Moved back to y = −15: front 35 > 30 saturates, sides 40.4 too.
        let r = read(
            vec![Segment::new(-50.0, 20.0, 50.0, 20.0)],
            Pose::new(0.0, -15.0, 0.0),
        );
        assert!(near(&r, &[30.0, 30.0, 30.0]), "{r:?}");
    }

    #[test]
    fn left_and_right_rays() {
        // A wall on the left, x = −10, running along +y: only the −30° ray sees it,
        // at 10 / sin 30° = 20.
        let r = read(
            vec![Segment::new(-10.0, -100.0, -10.0, 100.0)],
            Pose::default(),
        );
        assert!(near(&r, &[20.0, 30.0, 30.0]), "{r:?}");
        // Heading 90° (+x): a wall at y = −10 is now on the right.
        let r = read(
            vec![Segment::new(-100.0, -10.0, 100.0, -10.0)],
            Pose::from_degrees(0.0, 0.0, 90.0),
        );
        assert!(near(&r, &[30.0, 30.0, 20.0]), "{r:?}");
    }

    #[test]
    fn endpoint_on_the_ray() {
        // The front ray ends exactly on the wall's endpoint (0, 12).
        let r = read(vec![Segment::new(0.0, 12.0, 40.0, 12.0)], Pose::default());
        assert!((r[1] - 12.0).abs() < 1e-9, "{r:?}");
        // The right ray at 30° reaches x = 12·tan 30° = 6.93 on y = 12: inside.
        assert!((r[2] - 12.0 / 30f64.to_radians().cos()).abs() < 1e-9);
        assert_eq!(r[0], 30.0);
    }

    #[test]
    fn parallel_and_collinear() {
        // Parallel to the front ray, 1 cm to its side: the front ray misses; the
        // right ray at 30° crosses x = 1 at y = 1.73, inside the wall.
        let r = read(vec![Segment::new(1.0, 0.0, 1.0, 25.0)], Pose::default());
        assert_eq!(r[1], 30.0);
        assert!((r[2] - 2.0).abs() < 1e-9, "{r:?}");
        // Collinear with the front ray, from y = 8 to 18: the front reads 8.
        let r = read(vec![Segment::new(0.0, 8.0, 0.0, 18.0)], Pose::default());
        assert!(near(&r, &[30.0, 8.0, 30.0]), "{r:?}");
    }

    #[test]
    fn nearest_of_several() {
        let r = read(
            vec![
                Segment::new(-50.0, 25.0, 50.0, 25.0),
                Segment::new(-50.0, 15.0, 50.0, 15.0),
                Segment::new(-50.0, -5.0, 50.0, -5.0),
            ],
            Pose::default(),
        );
        assert!((r[1] - 15.0).abs() < 1e-9);
    }

    #[test]
    fn discs_are_seen() {
        let p = SensorSet::default();
        let mut out = vec![0.0; 3];
        let disc = Disc {
            center: Point2::new(0.0, 25.0),
            radius: 5.0,
        };
        p.measure(&ObstacleMap::default(), &[disc], &Pose::default(), &mut out);
        assert!(near(&out, &[30.0, 20.0, 30.0]), "{out:?}");
    }

    #[test]
    fn a_side_point_in_the_swept_corridor_counts_as_ahead() {
        let p = SensorSet::default();
        // Left ray reads 14: the point is 7 cm to the side (< 5 + 3), 12.12 ahead.
        let v = p.controller_view(&[14.0, 30.0, 30.0], 5.0);
        assert_eq!(v[0], 14.0);
        assert!(
            (v[1] - 14.0 * 30f64.to_radians().cos()).abs() < 1e-9,
            "{v:?}"
        );
        assert_eq!(v[2], 30.0);
        // Right ray reads 17: 8.5 cm to the side, outside the corridor.
        assert_eq!(
            p.controller_view(&[30.0, 25.0, 17.0], 5.0),
            [30.0, 25.0, 17.0]
        );
        // A nearer front reading wins.
        assert_eq!(p.controller_view(&[30.0, 6.0, 10.0], 5.0)[1], 6.0);
        // A ray at 90° never sees ahead.
        let q = SensorSet::uniform(&[-90.0, 0.0], 30.0);
        assert_eq!(q.controller_view(&[2.0, 30.0], 5.0), [2.0, 30.0, 30.0]);
    }

    #[test]
    fn grouping() {
        let p = SensorSet::uniform(&[-60.0, -20.0, 20.0, 60.0], 30.0);
        assert_eq!(p.group(&[10.0, 20.0, 25.0, 5.0]), [10.0, 30.0, 5.0]);
        assert_eq!(
            SensorSet::default().group(&[1.0, 2.0, 3.0]),
            [1.0, 2.0, 3.0]
        );
        assert!(SensorSet::paper(0.0).validate().is_err());
        assert_eq!(
            SensorSet::new(vec![]).validate(),
            Err(ParamError::NoRays),
            "a set needs rays"
        );
    }
}
