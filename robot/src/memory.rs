//! The sensor memory: a pre-processing block with state between the distance
//! sensors and the fuzzy controller.
//!
//! **Why.** With 30 cm rays at ±30°, the rays are blind beside the body: a wall
//! end leaves the side ray's view while it is still up to 30·cos 30° ≈ 26 cm ahead.
//! A memoryless controller then follows the goal rules and turns into the wall end.
//! The paper's Simulink model has no such block; it is this model's addition (see
//! `docs/robot.md`).
//!
//! **What.** For every ray the block outputs the closest reading seen within the
//! last `hold` cm of wheel travel, then lets it relax back towards the live reading
//! at `release` cm of reading per cm of travel:
//!
//! ```text
//! m_i = min(e_i, h_i + release · max(0, s_i − hold))
//! ```
//!
//! where `h_i` is the held reading and `s_i` the wheel travel since it was last
//! refreshed; whenever the live reading is at or below the output, `h_i = e_i` and
//! `s_i = 0`. Travel, not time, drives it, so the behaviour does not depend on the
//! step size or the speed, and wheel travel `(|v_l| + |v_r|)/2 · dt` also counts a
//! turn on the spot, so the memory never freezes. Side rays (non-zero angle) hold
//! for `side_hold` cm; front rays (angle 0) for `front_hold` cm, short by default,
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
}

impl Default for MemoryParams {
    fn default() -> Self {
        MemoryParams {
            side_hold: 35.0,
            front_hold: 0.0,
            release: 1.0,
        }
    }
}

impl MemoryParams {
    /// No memory at all: the output is the live reading.
    pub const NONE: MemoryParams = MemoryParams {
        side_hold: 0.0,
        front_hold: 0.0,
        release: f64::INFINITY,
    };

    /// Checks that the parameters are non-negative and not NaN.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("side_hold", self.side_hold),
            ("front_hold", self.front_hold),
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

    /// One step: `raw` live readings, `angles_deg` the rays' angles, `travel` the wheel
    /// travel (cm) since the previous step. Updates `state` and writes the processed
    /// readings to `out`. All slices have one entry per ray.
    pub fn step(
        &self,
        state: &mut MemoryState,
        angles_deg: &[f64],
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
            let hold = self.hold_for(angles_deg[i]);
            state.since[i] += travel;
            let relaxed = if state.since[i] <= hold {
                state.held[i]
            } else {
                state.held[i] + self.release * (state.since[i] - hold)
            };
            if raw[i] <= relaxed {
                state.held[i] = raw[i];
                state.since[i] = 0.0;
                out[i] = raw[i];
            } else {
                out[i] = relaxed;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES: [f64; 3] = [-30.0, 0.0, 30.0];

    fn run(p: &MemoryParams, st: &mut MemoryState, raw: [f64; 3], travel: f64) -> [f64; 3] {
        let mut out = [0.0; 3];
        p.step(st, &ANGLES, &raw, travel, &mut out);
        out
    }

    #[test]
    fn holds_then_releases_by_travel() {
        let p = MemoryParams {
            side_hold: 10.0,
            front_hold: 0.0,
            release: 2.0,
        };
        let mut st = MemoryState::new(3, 30.0);
        assert_eq!(
            run(&p, &mut st, [12.0, 12.0, 30.0], 1.0),
            [12.0, 12.0, 30.0]
        );
        // The wall disappears: the side ray holds 12 for 10 cm, the front lets go
        // at once (hold 0, 2 cm per cm).
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 4.0),
            [12.0, 20.0, 30.0]
        );
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 6.0),
            [12.0, 30.0, 30.0]
        );
        // 3 cm past the hold: 12 + 2·3 = 18.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 3.0),
            [18.0, 30.0, 30.0]
        );
        // A closer reading refreshes immediately.
        assert_eq!(
            run(&p, &mut st, [15.0, 30.0, 30.0], 1.0),
            [15.0, 30.0, 30.0]
        );
        assert_eq!(st.since[0], 0.0);
        // Standing still keeps the memory.
        assert_eq!(
            run(&p, &mut st, [30.0, 30.0, 30.0], 0.0),
            [15.0, 30.0, 30.0]
        );
    }

    #[test]
    fn step_size_independent() {
        let p = MemoryParams::default();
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
