//! The WMR dynamics block (paper eqs. 1-3): a differential-drive unicycle.
//!
//! θ is measured from +y, clockwise positive, so that
//! `θ̇ = (v_l − v_r)/l`, `ẋ = v sin θ`, `ẏ = v cos θ` with `v = (v_l + v_r)/2`:
//! a faster left wheel turns the robot right, as on a real differential drive.
//! Units: cm, s, rad.

use crate::world::geometry::heading_vector;
use nalgebra::Point2;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Position (cm) and heading θ (rad, from +y, clockwise positive, wrapped to (−π, π]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    /// x in cm.
    pub x: f64,
    /// y in cm.
    pub y: f64,
    /// Heading in rad.
    pub theta: f64,
}

impl Pose {
    /// A pose with heading in rad.
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Pose {
            x,
            y,
            theta: wrap_angle(theta),
        }
    }

    /// A pose with heading in degrees (the scenario files' unit).
    pub fn from_degrees(x: f64, y: f64, theta_deg: f64) -> Self {
        Pose::new(x, y, theta_deg.to_radians())
    }

    /// The position as a point.
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }
}

/// Wraps an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let r = a.rem_euclid(2.0 * PI); // [0, 2π)
    if r > PI {
        r - 2.0 * PI
    } else {
        r
    }
}

/// How a step is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Exact: the closed-form arc for wheel speeds held constant over the step.
    #[default]
    Exact,
    /// Forward Euler (the Simulink fixed-step default), kept for comparison.
    Euler,
}

/// Parameters of the kinematics block.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KinematicsParams {
    /// Distance `l` between the wheels, cm.
    pub wheel_base: f64,
    /// Body radius, cm (used for collisions, not by the equations of motion).
    pub radius: f64,
    /// Wheel speeds are clamped to ±this, cm/s.
    pub max_wheel_speed: f64,
    /// Integration method.
    pub integrator: Integrator,
}

impl Default for KinematicsParams {
    fn default() -> Self {
        KinematicsParams {
            wheel_base: 10.0,
            radius: 5.0,
            max_wheel_speed: 20.0,
            integrator: Integrator::Exact,
        }
    }
}

/// The time derivatives `(ẋ, ẏ, θ̇)` of eqs. (1)-(3).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Rates {
    /// ẋ, cm/s.
    pub dx: f64,
    /// ẏ, cm/s.
    pub dy: f64,
    /// θ̇, rad/s.
    pub dtheta: f64,
}

impl KinematicsParams {
    /// Clamps a wheel speed to the limit (NaN becomes 0: a dead actuator stops).
    pub fn clamp_speed(&self, v: f64) -> f64 {
        if v.is_nan() {
            0.0
        } else {
            v.clamp(-self.max_wheel_speed, self.max_wheel_speed)
        }
    }

    /// Eqs. (1)-(3) at `pose` for clamped wheel speeds.
    pub fn rates(&self, pose: &Pose, v_left: f64, v_right: f64) -> Rates {
        let (vl, vr) = (self.clamp_speed(v_left), self.clamp_speed(v_right));
        let v = 0.5 * (vl + vr);
        let h = heading_vector(pose.theta);
        Rates {
            dx: v * h.x,
            dy: v * h.y,
            dtheta: (vl - vr) / self.wheel_base,
        }
    }

    /// Advances `pose` by `dt` seconds with the wheel speeds held constant.
    pub fn step(&self, pose: &Pose, v_left: f64, v_right: f64, dt: f64) -> Pose {
        let (vl, vr) = (self.clamp_speed(v_left), self.clamp_speed(v_right));
        let v = 0.5 * (vl + vr);
        let omega = (vl - vr) / self.wheel_base;
        match self.integrator {
            Integrator::Euler => {
                let h = heading_vector(pose.theta);
                Pose::new(
                    pose.x + v * h.x * dt,
                    pose.y + v * h.y * dt,
                    pose.theta + omega * dt,
                )
            }
            Integrator::Exact => {
                // ∫ v sin(θ + ωt) dt over [0, dt] = v·dt·sinc(ωdt/2)·sin(θ + ωdt/2),
                // and likewise for cos: exact, and stable as ω → 0.
                let half = 0.5 * omega * dt;
                let chord = v * dt * sinc(half);
                let h = heading_vector(pose.theta + half);
                Pose::new(
                    pose.x + chord * h.x,
                    pose.y + chord * h.y,
                    pose.theta + omega * dt,
                )
            }
        }
    }
}

/// sin(x)/x, with its Taylor series near 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        x.sin() / x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> KinematicsParams {
        KinematicsParams::default()
    }

    #[test]
    fn wrap() {
        assert!((wrap_angle(PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-7.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.3) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn straight_line_along_heading() {
        let p = params();
        for integ in [Integrator::Exact, Integrator::Euler] {
            let k = KinematicsParams {
                integrator: integ,
                ..p
            };
            // Heading 0 is +y.
            let q = k.step(&Pose::new(1.0, 2.0, 0.0), 10.0, 10.0, 2.0);
            assert!((q.x - 1.0).abs() < 1e-12 && (q.y - 22.0).abs() < 1e-12);
            assert_eq!(q.theta, 0.0);
            // Heading 90° (clockwise from +y) is +x.
            let q = k.step(&Pose::from_degrees(0.0, 0.0, 90.0), 5.0, 5.0, 1.0);
            assert!((q.x - 5.0).abs() < 1e-12 && q.y.abs() < 1e-12);
        }
    }

    #[test]
    fn faster_left_wheel_turns_right() {
        let r = params().rates(&Pose::default(), 12.0, 8.0);
        assert!(r.dtheta > 0.0, "clockwise = right turn");
        let q = params().step(&Pose::default(), 12.0, 8.0, 1.0);
        assert!(q.x > 0.0 && q.theta > 0.0);
    }

    #[test]
    fn turning_on_the_spot() {
        for integ in [Integrator::Exact, Integrator::Euler] {
            let k = KinematicsParams {
                integrator: integ,
                ..params()
            };
            // ω = (5 − (−5))/10 = 1 rad/s; v = 0.
            let q = k.step(&Pose::new(3.0, 4.0, 0.0), 5.0, -5.0, 0.5);
            assert_eq!((q.x, q.y), (3.0, 4.0));
            assert!((q.theta - 0.5).abs() < 1e-15);
        }
    }

    #[test]
    fn exact_arc_matches_circle_and_fine_euler() {
        let k = params();
        // v = 10, ω = (12 − 8)/10 = 0.4 rad/s: a circle of radius 25 cm to the right.
        let start = Pose::new(0.0, 0.0, 0.0);
        let dt = 2.0;
        let exact = k.step(&start, 12.0, 8.0, dt);
        let r = 25.0;
        let phi: f64 = 0.4 * dt;
        assert!((exact.x - r * (1.0 - phi.cos())).abs() < 1e-12);
        assert!((exact.y - r * phi.sin()).abs() < 1e-12);
        assert!((exact.theta - phi).abs() < 1e-15);

        let euler = KinematicsParams {
            integrator: Integrator::Euler,
            ..k
        };
        let n = 200_000;
        let mut q = start;
        for _ in 0..n {
            q = euler.step(&q, 12.0, 8.0, dt / n as f64);
        }
        let err = ((q.x - exact.x).powi(2) + (q.y - exact.y).powi(2)).sqrt();
        assert!(err < 1e-3, "fine Euler differs by {err} cm");
        // And coarse Euler is visibly worse (first order).
        let coarse = euler.step(&start, 12.0, 8.0, dt);
        let coarse_err = ((coarse.x - exact.x).powi(2) + (coarse.y - exact.y).powi(2)).sqrt();
        assert!(coarse_err > 100.0 * err);
    }

    #[test]
    fn exact_steps_compose() {
        // Exact integration is step-size independent for constant wheel speeds.
        let k = params();
        let one = k.step(&Pose::new(0.0, 0.0, 0.3), 3.0, 9.0, 4.0);
        let mut q = Pose::new(0.0, 0.0, 0.3);
        for _ in 0..400 {
            q = k.step(&q, 3.0, 9.0, 0.01);
        }
        assert!((q.x - one.x).abs() < 1e-9 && (q.y - one.y).abs() < 1e-9);
        assert!((q.theta - one.theta).abs() < 1e-12);
    }

    #[test]
    fn speed_limit_and_nan() {
        let k = params();
        let q = k.step(&Pose::default(), 100.0, 100.0, 1.0);
        assert!((q.y - 20.0).abs() < 1e-12);
        let q = k.step(&Pose::default(), f64::NAN, 10.0, 1.0);
        assert!(q.x.is_finite() && q.y.is_finite());
    }
}
