//! A simple reactive baseline controller (no fuzzy logic), for comparison.
//!
//! It sees what the fuzzy controller sees (left, front and right readings after a
//! *short* sensor memory, Δd, Δθ) and computes wheel speeds in closed form:
//!
//! * forward speed `v = v_max · s(front)`, slowing near the target;
//! * turn rate `ω = k_goal · (−Δθ) · c + k_side · (p_left − p_right) + ω_front`,
//!   where `p = (1 − e/range)²` is a repulsion that grows as a side reading shrinks,
//!   `c = min(e)/range` fades goal seeking out near obstacles, and an obstacle ahead
//!   adds a turn towards the freer side (towards the goal on a tie).
//!
//! It is a standard Braitenberg-style avoider plus goal seeking, tuned by hand on
//! the paper's scenarios, so the comparison with the fuzzy controller is fair.

use serde::{Deserialize, Serialize};

/// Gains of the reactive baseline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReactiveParams {
    /// Cruise speed, cm/s.
    pub v_max: f64,
    /// Goal-seeking gain, (rad/s) per rad of heading error.
    pub k_goal: f64,
    /// Side repulsion gain, rad/s.
    pub k_side: f64,
    /// Front avoidance gain, rad/s.
    pub k_front: f64,
    /// Distance to the target below which the robot slows down, cm.
    pub slow_radius: f64,
}

impl Default for ReactiveParams {
    fn default() -> Self {
        ReactiveParams {
            v_max: 10.0,
            k_goal: 1.5,
            k_side: 2.0,
            k_front: 2.5,
            slow_radius: 10.0,
        }
    }
}

/// Inputs shared by the navigation controllers (after the sensor memory).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct NavInput {
    /// Left reading, cm.
    pub left: f64,
    /// Front reading, cm.
    pub front: f64,
    /// Right reading, cm.
    pub right: f64,
    /// Distance to the target, cm.
    pub delta_d: f64,
    /// Heading error θ − θ_F, rad.
    pub delta_theta: f64,
}

impl ReactiveParams {
    /// Wheel speeds `(v_left, v_right)` for `input`, with sensor range `range` and
    /// wheel base `wheel_base`.
    pub fn command(&self, input: &NavInput, range: f64, wheel_base: f64) -> (f64, f64) {
        let n = |e: f64| (e / range).clamp(0.0, 1.0);
        let (l, f, r) = (n(input.left), n(input.front), n(input.right));
        let push = |x: f64| (1.0 - x) * (1.0 - x);
        let clear = l.min(f).min(r);
        let mut omega = -self.k_goal * input.delta_theta * clear;
        // Repulsion: a closer left obstacle turns right (ω > 0 is clockwise).
        omega += self.k_side * (push(l) - push(r));
        if f < 1.0 {
            // Turn towards the freer side: +1 = right (ω > 0), −1 = left.
            let side = if (r - l).abs() > 1e-3 {
                (r - l).signum()
            } else if input.delta_theta > 0.0 {
                -1.0
            } else {
                1.0
            };
            omega += side * self.k_front * push(f);
        }
        let slow = (input.delta_d / self.slow_radius).clamp(0.0, 1.0);
        let v = self.v_max * (0.25 + 0.75 * f) * slow;
        let half = 0.5 * omega * wheel_base;
        // θ̇ = (v_l − v_r)/l.
        (v + half, v - half)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cmd(l: f64, f: f64, r: f64, dd: f64, dth_deg: f64) -> (f64, f64) {
        ReactiveParams::default().command(
            &NavInput {
                left: l,
                front: f,
                right: r,
                delta_d: dd,
                delta_theta: dth_deg.to_radians(),
            },
            30.0,
            10.0,
        )
    }

    #[test]
    fn goal_seeking_turns_the_right_way() {
        let (vl, vr) = cmd(30.0, 30.0, 30.0, 100.0, 40.0);
        assert!(vr > vl, "Δθ > 0: turn left, right wheel faster");
        let (vl, vr) = cmd(30.0, 30.0, 30.0, 100.0, -40.0);
        assert!(vl > vr);
        let (vl, vr) = cmd(30.0, 30.0, 30.0, 100.0, 0.0);
        assert_eq!(vl, vr);
    }

    #[test]
    fn avoids_and_stops() {
        let (vl, vr) = cmd(10.0, 30.0, 30.0, 100.0, 0.0);
        assert!(vl > vr, "obstacle on the left: turn right");
        let (vl, vr) = cmd(25.0, 8.0, 15.0, 100.0, 0.0);
        assert!(vr > vl, "more room left: turn left");
        let (vl, vr) = cmd(30.0, 30.0, 30.0, 0.0, 0.0);
        assert_eq!((vl, vr), (0.0, 0.0));
    }
}
