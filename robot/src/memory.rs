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
}

impl Default for MemoryParams {
    fn default() -> Self {
        MemoryParams {
            side_hold: 35.0,
            front_hold: 0.0,
            release: 1.0,
            floor: 20.0,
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
    };

    /// Checks that the parameters are non-negative and not NaN.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("side_hold", self.side_hold),
            ("front_hold", self.front_hold),
            ("floor", self.floor),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} must be finite and >= 0, got {v}"));
            }
        }
        if self.release.is_nan() || self.release <= 0.0 {
            return Err(format!("release must be > 0, got {}", self.release));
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
}

impl MemoryState {
    /// The empty memory for `n` rays of range `range`: nothing remembered.
    pub fn new(n: usize, range: f64) -> Self {
        MemoryState {
            held: vec![range; n],
            since: vec![0.0; n],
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

    /// One step: `raw` live readings of rays with range `range`, `angles_deg` the rays'
    /// angles, `travel` the wheel travel (cm) since the previous step. Updates `state`
    /// and writes the processed readings to `out`. All slices have one entry per ray.
    pub fn step(
        &self,
        state: &mut MemoryState,
        angles_deg: &[f64],
        range: f64,
        raw: &[f64],
        travel: f64,
        out: &mut [f64],
    ) {
        let travel = if travel.is_finite() {
            travel.max(0.0)
        } else {
            0.0
        };
        for i in 0..out.len() {
            if raw[i] < range {
                state.held[i] = raw[i];
                state.since[i] = 0.0;
                out[i] = raw[i];
                continue;
            }
            let hold = self.hold_for(angles_deg[i]);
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

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES: [f64; 3] = [-30.0, 0.0, 30.0];

    fn run(p: &MemoryParams, st: &mut MemoryState, raw: [f64; 3], travel: f64) -> [f64; 3] {
        let mut out = [0.0; 3];
        p.step(st, &ANGLES, 30.0, &raw, travel, &mut out);
        out
    }

    #[test]
    fn holds_then_releases_by_travel() {
        let p = MemoryParams {
            side_hold: 10.0,
            front_hold: 0.0,
            release: 2.0,
            floor: 0.0,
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
