//! The sensor memory: a pre-processing block with state between the distance
//! sensors and the fuzzy controller.
//!
//! **Why.** With 30 cm rays at ±30°, the rays are blind beside the body: a wall
//! end leaves the side ray's view while it is still up to 30·cos 30° ≈ 26 cm ahead.
//! A memoryless controller then follows the goal rules and turns into the wall end.
//! The paper's Simulink model has no such block; it is this model's addition (see
//! `docs/robot.md`).
//!
//! **What.** Each ray's output is its live reading while the ray detects
//! something (reads less than the range). When the ray loses sight, the block keeps
//! showing the last detection for `hold` cm of wheel travel, then releases it
//! towards the range at `release` cm of reading per cm of travel:
//!
//! ```text
//! detecting (e_i < range):  m_i = e_i,  h_i = e_i,  s_i = 0
//! otherwise:                s_i += travel
//!                           m_i = min(e_i, max(floor, h_i + release · max(0, s_i − hold)))
//! ```
//!
//! `h_i` is the last detection and `s_i` the wheel travel since. A remembered
//! reading is shown no closer than `floor` (20 cm, the middle of the medium zone):
//! memory only says "something was on this side, do not turn towards it", while a
//! live reading alone can say "close" and make the robot turn away.
//!
//! Travel, not time, drives the block, so its behaviour does not depend on the
//! step size or the speed; wheel travel `(|v_l| + |v_r|)/2 · dt` also counts a turn
//! on the spot, so the memory never freezes. Side rays (non-zero angle) hold for
//! `side_hold` cm; front rays (angle 0) for `front_hold` cm, none by default,
//! because a remembered obstacle ahead would keep a turning robot turning.
//!
//! **The point memory.** A held ray reading keeps its distance but not its
//! geometry: once the robot turns, "20 cm on the left" is no longer where the wall
//! end is. So the block also remembers where the rays hit, in the odometry frame
//! ([`MemoryParams::remember_points`], kept for `point_hold` cm of wheel travel),
//! and [`MemoryParams::point_view`] shows a remembered point that lies ahead in the
//! body's swept corridor as a live reading of it would be shown. Its weights are
//! ramps, so the view is a continuous function of the pose.

use crate::blocks::kinematics::Pose;
use crate::blocks::sensors::SensorSet;
use crate::error::ParamError;
use serde::{Deserialize, Serialize};

/// Parameters of the sensor memory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MemoryParams {
    /// Hold distance for side rays, cm of wheel travel.
    pub side_hold: f64,
    /// Hold distance for front rays, cm of wheel travel.
    pub front_hold: f64,
    /// Release slope after the hold, cm of reading per cm of wheel travel.
    pub release: f64,
    /// A remembered reading is shown no closer than this, cm: memory says "something
    /// was there" (the medium zone), only a live reading can say "close".
    pub floor: f64,
    /// Remembered obstacle points (see [`MemoryParams::remember_points`]) are kept
    /// for this much wheel travel, cm; 0 turns the point memory off.
    pub point_hold: f64,
}

impl Default for MemoryParams {
    fn default() -> Self {
        MemoryParams {
            side_hold: 35.0,
            front_hold: 0.0,
            release: 1.0,
            floor: 20.0,
            point_hold: 40.0,
        }
    }
}

impl MemoryParams {
    /// No memory at all: the output is the live reading.
    pub const NONE: MemoryParams = MemoryParams {
        side_hold: 0.0,
        front_hold: 0.0,
        release: f64::INFINITY,
        floor: 0.0,
        point_hold: 0.0,
    };

    /// Checks that the parameters are non-negative and not NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("side_hold", self.side_hold),
            ("front_hold", self.front_hold),
            ("floor", self.floor),
            ("point_hold", self.point_hold),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::out_of_range(name, "finite and >= 0", v));
            }
        }
        if self.release.is_nan() || self.release <= 0.0 {
            return Err(ParamError::out_of_range("release", "> 0", self.release));
        }
        Ok(())
    }
}

/// The memory's state: per ray, the held reading and the wheel travel since.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MemoryState {
    /// Held reading per ray, cm.
    pub held: Vec<f64>,
    /// Wheel travel since each held reading was refreshed, cm.
    pub since: Vec<f64>,
    /// Remembered obstacle points `[x, y, odometer when seen]`, oldest first.
    #[serde(default)]
    pub points: Vec<[f64; 3]>,
    /// Total wheel travel, cm (the clock of the point memory).
    #[serde(default)]
    pub odometer: f64,
}

impl MemoryState {
    /// The empty memory for `n` rays of range `range`: nothing remembered.
    pub fn new(n: usize, range: f64) -> Self {
        MemoryState {
            held: vec![range; n],
            since: vec![0.0; n],
            points: Vec::new(),
            odometer: 0.0,
        }
    }

    /// The empty memory for the rays of `sensors`: nothing remembered.
    pub fn for_sensors(sensors: &SensorSet) -> Self {
        MemoryState {
            held: sensors.rays().iter().map(|r| r.range).collect(),
            ..MemoryState::new(sensors.count(), 0.0)
        }
    }
}

impl MemoryParams {
    fn hold_for(&self, angle_deg: f64) -> f64 {
        if angle_deg.abs() <= 1e-9 {
            self.front_hold
        } else {
            self.side_hold
        }
    }

    /// One step: `raw` live readings of the rays of `sensors`, `travel` the wheel
    /// travel (cm) since the previous step. Updates `state` and writes the processed
    /// readings to `out`. All slices have one entry per ray.
    pub fn step(
        &self,
        state: &mut MemoryState,
        sensors: &SensorSet,
        raw: &[f64],
        travel: f64,
        out: &mut [f64],
    ) {
        let travel = if travel.is_finite() {
            travel.max(0.0)
        } else {
            0.0
        };
        for (i, ray) in sensors.rays().iter().enumerate().take(out.len()) {
            if raw[i] < ray.range {
                state.held[i] = raw[i];
                state.since[i] = 0.0;
                out[i] = raw[i];
                continue;
            }
            let hold = self.hold_for(ray.angle_deg);
            state.since[i] += travel;
            let relaxed = if state.since[i] <= hold {
                state.held[i]
            } else {
                state.held[i] + self.release * (state.since[i] - hold)
            };
            out[i] = raw[i].min(relaxed.max(self.floor));
        }
    }
}

/// The point memory records the rays' hits once per this much wheel travel, cm
/// (0.5 cm divided by the golden ratio: incommensurate with the 0.5 cm a robot at
/// 10 cm/s travels per 0.05 s step, so the record schedule never sits on a tie).
pub const POINT_SPACING: f64 = 0.309_016_994;

/// At most this many remembered points are kept (the oldest go first).
pub const MAX_POINTS: usize = 4096;

/// Over the last this many cm of their `point_hold`, remembered points fade out.
pub const POINT_FADE: f64 = 10.0;

/// A remembered point within this many cm of the line of travel counts for the
/// front only, not (fully) for the side it lies on: it is straight ahead, as a
/// front-ray hit is.
pub const POINT_CENTRE_BAND: f64 = 2.0;

/// A remembered point less than this many cm ahead of the centre fades out of the
/// view: it lies beside the body, not in its path.
pub const POINT_AHEAD_FADE: f64 = 2.0;

fn ramp(x: f64, zero_at: f64, one_at: f64) -> f64 {
    ((x - zero_at) / (one_at - zero_at)).clamp(0.0, 1.0)
}

impl MemoryParams {
    /// The point memory, one step: advances the odometer by `travel` (cm of wheel
    /// travel since the previous step) and forgets points older than `point_hold`
    /// cm of travel. Each time the odometer passes a multiple of [`POINT_SPACING`],
    /// it remembers where each ray of `seen` (readings of the rays of `sensors` from
    /// `pose`; a ray's range = nothing seen) hit an obstacle, in the odometry frame. The
    /// schedule depends on travel only, so the memory is the same at any step size.
    pub fn remember_points(
        &self,
        state: &mut MemoryState,
        pose: &Pose,
        sensors: &SensorSet,
        seen: &[f64],
        travel: f64,
    ) {
        let before = state.odometer;
        if travel.is_finite() {
            state.odometer += travel.max(0.0);
        }
        if self.point_hold <= 0.0 {
            state.points.clear();
            return;
        }
        let odometer = state.odometer;
        let stale = state
            .points
            .iter()
            .position(|p| odometer - p[2] < self.point_hold)
            .unwrap_or(state.points.len());
        state.points.drain(..stale);
        let first = state.points.is_empty() && before == 0.0;
        if !first && (odometer / POINT_SPACING).floor() <= (before / POINT_SPACING).floor() {
            return;
        }
        for (d, ray) in seen.iter().zip(sensors.rays()) {
            if d.is_nan() || *d >= ray.range {
                continue;
            }
            let (sin, cos) = (pose.theta + ray.angle_deg.to_radians()).sin_cos();
            state
                .points
                .push([pose.x + d * sin, pose.y + d * cos, odometer]);
        }
        if state.points.len() > MAX_POINTS {
            let extra = state.points.len() - MAX_POINTS;
            state.points.drain(..extra);
        }
    }

    /// Lowers the controller's `view` (left, front, right, cm) for the remembered
    /// points that lie ahead of `pose` in the body's swept corridor: the front to
    /// the point's distance ahead, the point's side to its distance, as live
    /// readings of such a point do in
    /// [`crate::blocks::sensors::SensorSet::controller_view`]. A point counts fully
    /// within `radius` of the line of travel and not at all beyond `corridor`;
    /// in between, and for a point less than [`POINT_AHEAD_FADE`] ahead or in the
    /// last [`POINT_FADE`] cm of its hold, it is shown proportionally farther (up
    /// to `range`, nothing). So the view is a continuous function of the pose: a
    /// tiny change of the path changes the controller's input only a little.
    pub fn point_view(
        &self,
        state: &MemoryState,
        pose: &Pose,
        radius: f64,
        corridor: f64,
        range: f64,
        view: &mut [f64; 3],
    ) {
        let (sin, cos) = pose.theta.sin_cos();
        let fade = POINT_FADE.min(self.point_hold);
        for p in &state.points {
            let (dx, dy) = (p[0] - pose.x, p[1] - pose.y);
            let ahead = dx * sin + dy * cos;
            let side = dx * cos - dy * sin;
            let age = state.odometer - p[2];
            let w = ramp(side.abs(), radius, corridor)
                .max(ramp(ahead, POINT_AHEAD_FADE, 0.0))
                .max(ramp(age, self.point_hold - fade, self.point_hold));
            if w >= 1.0 {
                continue;
            }
            let shown = |d: f64, w: f64| d + (range - d) * w;
            let ahead = ahead.max(0.0);
            view[1] = view[1].min(shown(ahead, w));
            let dist = ahead.hypot(side);
            // Left counts it from POINT_CENTRE_BAND left of the line on, right
            // likewise; on the line, neither (it is ahead).
            let left = w.max(ramp(side, -POINT_CENTRE_BAND, 0.0));
            let right = w.max(ramp(side, POINT_CENTRE_BAND, 0.0));
            view[0] = view[0].min(shown(dist, left));
            view[2] = view[2].min(shown(dist, right));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(p: &MemoryParams, st: &mut MemoryState, raw: [f64; 3], travel: f64) -> [f64; 3] {
        let mut out = [0.0; 3];
        p.step(st, &SensorSet::default(), &raw, travel, &mut out);
        out
    }

    #[test]
    fn holds_then_releases_by_travel() {
        let p = MemoryParams {
            side_hold: 10.0,
            front_hold: 0.0,
            release: 2.0,
            floor: 0.0,
            point_hold: 0.0,
        };
        let mut st = MemoryState::new(3, 30.0);
        assert_eq!(
            run(&p, &mut st, [12.0, 12.0, 30.0], 1.0),
            [12.0, 12.0, 30.0]
        );
        // While detecting, the output follows the live reading, up or down.
        assert_eq!(
            run(&p, &mut st, [14.0, 13.0, 30.0], 1.0),
            [14.0, 13.0, 30.0]
        );
        // The wall disappears: the side ray holds 14 for 10 cm, the front lets go
        // at once (hold 0, 2 cm per cm).
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 4.0),
            [14.0, 21.0, 30.0]
        );
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 6.0),
            [14.0, 30.0, 30.0]
        );
        // 3 cm past the hold: 14 + 2·3 = 20.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 3.0),
            [20.0, 30.0, 30.0]
        );
        // A new detection, even a farther one, replaces the memory at once.
        assert_eq!(
            run(&p, &mut st, [25.0, 30.0, 30.0], 1.0),
            [25.0, 30.0, 30.0]
        );
        assert_eq!(st.since[0], 0.0);
        // Standing still keeps the memory.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 0.0),
            [25.0, 30.0, 30.0]
        );
    }

    #[test]
    fn step_size_independent() {
        let p = MemoryParams {
            floor: 0.0,
            ..MemoryParams::default()
        };
        let mut a = MemoryState::new(3, 30.0);
        let mut b = MemoryState::new(3, 30.0);
        run(&p, &mut a, [10.0, 10.0, 10.0], 0.0);
        run(&p, &mut b, [10.0, 10.0, 10.0], 0.0);
        let one = run(&p, &mut a, [30.0, 30.0, 30.0], 40.0);
        let mut many = [0.0; 3];
        for _ in 0..400 {
            many = run(&p, &mut b, [30.0, 30.0, 30.0], 0.1);
        }
        for k in 0..3 {
            assert!((one[k] - many[k]).abs() < 1e-9, "{one:?} {many:?}");
        }
        assert!(
            (one[0] - 15.0).abs() < 1e-9,
            "35 cm hold then 5 cm at 1 cm/cm"
        );
    }

    #[test]
    fn floor_limits_only_remembered_readings() {
        let p = MemoryParams::default();
        let mut st = MemoryState::new(3, 30.0);
        // Live close readings pass through.
        assert_eq!(run(&p, &mut st, [8.0, 8.0, 8.0], 1.0), [8.0, 8.0, 8.0]);
        // Remembered, every ray shows the floor (20), never the 8 it saw.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 5.0),
            [20.0, 20.0, 20.0]
        );
        // The front (no hold, 1 cm per cm) has let go after 8 + 5 + 17 = 30; the
        // sides still hold.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 17.0),
            [20.0, 30.0, 20.0]
        );
        // After 35 cm the sides release: 8 + 1·(40 − 35) = 13 < floor, still 20.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 18.0),
            [20.0, 30.0, 20.0]
        );
        // 8 + 1·(57 − 35) = 30.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 17.0),
            [30.0, 30.0, 30.0]
        );
    }

    #[test]
    fn points_are_remembered_by_travel_and_forgotten() {
        let p = MemoryParams::default();
        let mut st = MemoryState::new(3, 30.0);
        let pose = Pose::default();
        // The first step records the hits (front ray 12 cm ahead: (0, 12)).
        p.remember_points(
            &mut st,
            &pose,
            &SensorSet::default(),
            &[30.0, 12.0, 30.0],
            0.0,
        );
        assert_eq!(st.points, vec![[0.0, 12.0, 0.0]]);
        // Less than POINT_SPACING of travel: nothing new.
        p.remember_points(
            &mut st,
            &pose,
            &SensorSet::default(),
            &[30.0, 11.9, 30.0],
            0.1,
        );
        assert_eq!(st.points.len(), 1);
        // Past a multiple of the spacing: the hits are recorded.
        p.remember_points(
            &mut st,
            &pose,
            &SensorSet::default(),
            &[20.0, 11.8, 30.0],
            0.3,
        );
        assert_eq!(st.points.len(), 3);
        let left = st.points[1];
        assert!((left[0] + 10.0).abs() < 1e-9 && (left[1] - 20.0 * 0.75f64.sqrt()).abs() < 1e-9);
        // Older than point_hold (40 cm of travel): forgotten.
        p.remember_points(&mut st, &pose, &SensorSet::default(), &[30.0; 3], 39.7);
        assert_eq!(st.points.len(), 2, "the first point is 40.1 cm old");
        p.remember_points(&mut st, &pose, &SensorSet::default(), &[30.0; 3], 0.5);
        assert!(st.points.is_empty());
        // Off: nothing is kept.
        let off = MemoryParams::NONE;
        off.remember_points(&mut st, &pose, &SensorSet::default(), &[5.0; 3], 1.0);
        assert!(st.points.is_empty());
    }

    #[test]
    fn remembered_points_in_the_corridor_are_ahead() {
        let p = MemoryParams::default();
        let pose = Pose::default();
        let view = |points: Vec<[f64; 3]>| {
            let st = MemoryState {
                points,
                odometer: 0.0,
                ..MemoryState::new(3, 30.0)
            };
            let mut v = [30.0; 3];
            p.point_view(&st, &pose, 5.0, 8.0, 30.0, &mut v);
            v
        };
        // Straight ahead: the front only.
        assert_eq!(view(vec![[0.0, 10.0, 0.0]]), [30.0, 10.0, 30.0]);
        // 4 cm to the left, 10 ahead: in the body's path; the left sees it too.
        let v = view(vec![[-4.0, 10.0, 0.0]]);
        assert_eq!(v[1], 10.0);
        assert!((v[0] - 116f64.sqrt()).abs() < 1e-9 && v[2] == 30.0, "{v:?}");
        // 6.5 cm to the right: half-way out of the corridor, shown half-way to 30.
        let v = view(vec![[6.5, 10.0, 0.0]]);
        assert!((v[1] - 20.0).abs() < 1e-9, "{v:?}");
        // Beyond the corridor, or behind: nothing.
        assert_eq!(view(vec![[8.5, 10.0, 0.0], [0.0, -3.0, 0.0]]), [30.0; 3]);
        // Fading out over the last 10 cm of the 40 cm hold.
        assert!((view(vec![[0.0, 10.0, -35.0]])[1] - 20.0).abs() < 1e-9);
    }

    #[test]
    fn none_is_transparent() {
        let p = MemoryParams::NONE;
        let mut st = MemoryState::new(3, 30.0);
        run(&p, &mut st, [5.0, 5.0, 5.0], 0.0);
        assert_eq!(run(&p, &mut st, [30.0, 29.0, 7.0], 0.5), [30.0, 29.0, 7.0]);
        assert!(p.validate().is_ok());
        assert!(MemoryParams {
            release: 0.0,
            ..Default::default()
        }
        .validate()
        .is_err());
    }
}
