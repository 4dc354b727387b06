//! The safety reflex: a last check between the navigation controller and the
//! wheels (an addition to the paper, see `docs/robot.md`).
//!
//! The controller's turns are pivots and arcs: they move the body's centre. Where a
//! wall end lies between the rays, a pivot about the inner wheel can sweep the body
//! into it. The reflex predicts where the commanded wheel speeds take the centre in
//! [`ReflexParams::horizon`] seconds (the exact arc of [`KinematicsParams::step`]);
//! if that brings the body closer than [`ReflexParams::margin`] to an obstacle point
//! the robot knows of (a live ray hit, or a point of the point memory in
//! [`crate::control::memory`]), and closer than it is now, the robot turns on the spot
//! instead: the same turn rate, no forward speed. A disc turning about its centre
//! cannot touch anything it does not touch already. When the controller does not
//! turn, the reflex turns away from the nearest such point at [`ReflexParams::spin`].

use crate::blocks::kinematics::{KinematicsParams, Pose};
use crate::error::ParamError;
use serde::{Deserialize, Serialize};

/// Parameters of the safety reflex.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReflexParams {
    /// Clearance (body edge to a known point) the commanded motion must keep, cm;
    /// 0 turns the reflex off.
    pub margin: f64,
    /// How far ahead the motion is predicted, s.
    pub horizon: f64,
    /// Wheel speed of a turn on the spot when the controller does not turn, cm/s.
    pub spin: f64,
}

impl Default for ReflexParams {
    fn default() -> Self {
        ReflexParams {
            margin: 2.0,
            horizon: 0.5,
            spin: 2.5,
        }
    }
}

impl ReflexParams {
    /// No reflex: the controller's command passes unchanged.
    pub const OFF: ReflexParams = ReflexParams {
        margin: 0.0,
        horizon: 0.0,
        spin: 0.0,
    };

    /// Checks that the parameters are finite and non-negative.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("margin", self.margin),
            ("horizon", self.horizon),
            ("spin", self.spin),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::out_of_range(
                    format!("reflex {name}"),
                    "finite and >= 0",
                    v,
                ));
            }
        }
        Ok(())
    }

    /// The wheel speeds to apply instead of the commanded `(v_left, v_right)` at
    /// `pose`, given the obstacle points the robot knows of.
    ///
    /// A point is endangered when the predicted clearance to it falls below
    /// `margin` and is smaller than now; the danger grows linearly to 1 at half the
    /// margin and as the approach over the horizon grows to [`APPROACH_FULL`]. The
    /// forward speed is scaled by one minus the largest danger; the turn rate is
    /// kept, and raised towards `spin` (away from the most endangered point) when
    /// it is slower. Both are continuous in the pose and the points, so a tiny
    /// change of the path changes the wheel speeds only a little.
    pub fn apply(
        &self,
        kin: &KinematicsParams,
        pose: &Pose,
        command: (f64, f64),
        points: impl Iterator<Item = [f64; 2]>,
    ) -> (f64, f64) {
        let (vl, vr) = (kin.clamp_speed(command.0), kin.clamp_speed(command.1));
        if self.margin <= 0.0 || vl + vr <= 0.0 {
            return (vl, vr);
        }
        let next = kin.step(pose, vl, vr, self.horizon);
        let (sin, cos) = pose.theta.sin_cos();
        // The largest danger and its point's side (negative = left).
        let (mut danger, mut side) = (0.0f64, 0.0);
        for [x, y] in points {
            let later = (x - next.x).hypot(y - next.y) - kin.radius;
            let now = (x - pose.x).hypot(y - pose.y) - kin.radius;
            let d =
                ramp(later, self.margin, 0.5 * self.margin) * ramp(now - later, 0.0, APPROACH_FULL);
            if d > danger {
                danger = d;
                side = (x - pose.x) * cos - (y - pose.y) * sin;
            }
        }
        if danger <= 0.0 {
            return (vl, vr);
        }
        let v = 0.5 * (vl + vr) * (1.0 - danger);
        let mut w = 0.5 * (vl - vr);
        if w.abs() < self.spin {
            // Point on the left: turn right (left wheel forward), and vice versa.
            let away = if side < 0.0 { self.spin } else { -self.spin };
            w += danger * (away - w);
        }
        (v + w, v - w)
    }
}

/// The approach (cm over the horizon) at which a point's danger is full. Gentle
/// slopes keep the wheel speeds a smooth function of the pose: a steeper ramp here
/// amplified a 1e-13 rad change of the start heading to 2e-9 cm within 6 steps.
pub const APPROACH_FULL: f64 = 0.5;

fn ramp(x: f64, zero_at: f64, one_at: f64) -> f64 {
    ((x - zero_at) / (one_at - zero_at)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: KinematicsParams = KinematicsParams {
        wheel_base: 10.0,
        radius: 5.0,
        max_wheel_speed: 20.0,
        integrator: crate::blocks::kinematics::Integrator::Exact,
    };

    #[test]
    fn free_motion_passes_unchanged() {
        let r = ReflexParams::default();
        let pose = Pose::default();
        // A point 20 cm ahead: 0.5 s at 10 cm/s leaves 15 cm.
        assert_eq!(
            r.apply(&K, &pose, (10.0, 10.0), [[0.0, 20.0]].into_iter()),
            (10.0, 10.0)
        );
        // Moving away from a close point is never stopped.
        assert_eq!(
            r.apply(&K, &pose, (10.0, 10.0), [[0.0, -6.0]].into_iter()),
            (10.0, 10.0)
        );
        assert_eq!(
            ReflexParams::OFF.apply(&K, &pose, (10.0, 10.0), [[0.0, 6.0]].into_iter()),
            (10.0, 10.0)
        );
    }

    #[test]
    fn a_pivot_into_a_point_becomes_a_turn_on_the_spot() {
        let r = ReflexParams::default();
        let pose = Pose::default();
        // Pivot right about the right wheel (5, 0) with a point 6.8 cm ahead, 1 cm
        // left: in 0.5 s the centre swings to (0.16, 1.24), 0.68 cm of clearance
        // from it (under half the 2 cm margin). Same turn rate, no forward speed.
        let (vl, vr) = r.apply(&K, &pose, (5.0, 0.0), [[-1.0, 6.8]].into_iter());
        assert_eq!((vl, vr), (2.5, -2.5));
        let next = K.step(&pose, vl, vr, 1.0);
        assert!(next.x.abs() < 1e-12 && next.y.abs() < 1e-12);
        // At 7.5 cm ahead the predicted clearance is 1.37 cm: the forward speed is
        // only scaled down (by (2 - 1.37)/(2 - 1) = 0.63), the turn rate kept.
        let (vl, vr) = r.apply(&K, &pose, (5.0, 0.0), [[-1.0, 7.5]].into_iter());
        assert!((vl - vr - 5.0).abs() < 1e-12, "{vl} {vr}");
        let v = 0.5 * (vl + vr);
        assert!(v > 0.85 && v < 1.0, "{v}");
    }

    #[test]
    fn the_command_is_continuous_in_the_points() {
        let r = ReflexParams::default();
        let pose = Pose::default();
        // Moving a point by 1e-6 cm changes the wheel speeds by about as little.
        let mut last = r.apply(&K, &pose, (5.0, 0.0), [[-1.0, 6.8]].into_iter());
        for i in 1..=2000 {
            let y = 6.8 + i as f64 * 1e-3;
            let now = r.apply(&K, &pose, (5.0, 0.0), [[-1.0, y]].into_iter());
            assert!(
                (now.0 - last.0).abs() < 0.02 && (now.1 - last.1).abs() < 0.02,
                "{y}: {last:?} -> {now:?}"
            );
            last = now;
        }
        assert_eq!(last, (5.0, 0.0), "8.8 cm ahead: free");
    }

    #[test]
    fn straight_at_a_point_turns_away_from_its_side() {
        let r = ReflexParams::default();
        let pose = Pose::default();
        // A point ahead and a little to the right: turn left (right wheel forward).
        assert_eq!(
            r.apply(&K, &pose, (10.0, 10.0), [[1.0, 9.0]].into_iter()),
            (-2.5, 2.5)
        );
        assert_eq!(
            r.apply(&K, &pose, (10.0, 10.0), [[-1.0, 9.0]].into_iter()),
            (2.5, -2.5)
        );
        assert!(ReflexParams {
            margin: -1.0,
            ..Default::default()
        }
        .validate()
        .is_err());
    }
}
