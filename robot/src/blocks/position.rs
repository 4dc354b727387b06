//! The Position and Direction block (paper §2.2): distance and angle to the target.
//!
//! `θ_F = atan2(x_t − x, y_t − y)` is the bearing of the target in the heading
//! convention (from +y, clockwise positive), and `Δθ = θ − θ_F` wrapped to (−π, π].
//! So Δθ > 0 means the robot points clockwise (to the right) of the target and must
//! turn left, which needs the right wheel faster.
//!
//! The paper's three-case formula (adding or subtracting π when θ_F < 0) comes from
//! the one-argument `atan` of eq. (4); with `atan2` and a wrap it is not needed, and
//! taken literally it gives a correction off by π. See `docs/robot.md`.

use crate::blocks::kinematics::{wrap_angle, Pose};
use serde::{Deserialize, Serialize};

/// Outputs of the P&D block.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Bearing {
    /// Distance to the target, cm.
    pub delta_d: f64,
    /// Heading error θ − θ_F in (−π, π], rad.
    pub delta_theta: f64,
    /// Target bearing θ_F in (−π, π], rad.
    pub theta_f: f64,
}

/// Computes Δd, Δθ and θ_F for a robot at `pose` heading for `(target_x, target_y)`.
///
/// At the target itself (Δd = 0) the bearing is undefined; θ_F is then the heading, so
/// Δθ = 0.
pub fn position_direction(pose: &Pose, target_x: f64, target_y: f64) -> Bearing {
    let dx = target_x - pose.x;
    let dy = target_y - pose.y;
    let delta_d = dx.hypot(dy);
    let theta_f = if delta_d == 0.0 {
        pose.theta
    } else {
        dx.atan2(dy)
    };
    Bearing {
        delta_d,
        delta_theta: wrap_angle(pose.theta - theta_f),
        theta_f,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    fn pd(x: f64, y: f64, deg: f64, tx: f64, ty: f64) -> Bearing {
        position_direction(&Pose::from_degrees(x, y, deg), tx, ty)
    }

    #[test]
    fn straight_ahead_is_zero() {
        let b = pd(0.0, 0.0, 0.0, 0.0, 100.0);
        assert_eq!(b.delta_theta, 0.0);
        assert_eq!(b.delta_d, 100.0);
        let b = pd(10.0, 10.0, 90.0, 30.0, 10.0);
        assert!(b.delta_theta.abs() < 1e-12 && (b.delta_d - 20.0).abs() < 1e-12);
    }

    #[test]
    fn bearings_in_the_heading_convention() {
        // +x is 90°, −x is −90°, −y is 180°.
        assert!((pd(0.0, 0.0, 0.0, 5.0, 0.0).theta_f - FRAC_PI_2).abs() < 1e-12);
        assert!((pd(0.0, 0.0, 0.0, -5.0, 0.0).theta_f + FRAC_PI_2).abs() < 1e-12);
        assert!((pd(0.0, 0.0, 0.0, 0.0, -5.0).theta_f - PI).abs() < 1e-12);
        assert!((pd(0.0, 0.0, 0.0, 3.0, 3.0).theta_f - FRAC_PI_4).abs() < 1e-12);
    }

    #[test]
    fn sign_means_turn_left_when_positive() {
        // Target up-left of a robot facing +y: the robot points right of it, Δθ > 0.
        let b = pd(0.0, 0.0, 0.0, -350.0, 100.0);
        assert!(b.delta_theta > 0.0);
        assert!((b.delta_theta - (350f64).atan2(100.0)).abs() < 1e-12);
        // Target to the right: Δθ < 0.
        assert!(pd(0.0, 0.0, 0.0, 300.0, 200.0).delta_theta < 0.0);
    }

    #[test]
    fn wraps_across_the_back() {
        // Facing 170°, target at bearing −170°: the short way is 20° clockwise,
        // so θ − θ_F = 340° wraps to −20°.
        let tx = (-170f64).to_radians().sin() * 10.0;
        let ty = (-170f64).to_radians().cos() * 10.0;
        let b = pd(0.0, 0.0, 170.0, tx, ty);
        assert!((b.delta_theta + 20f64.to_radians()).abs() < 1e-9);
        // And the other way round.
        let tx = 170f64.to_radians().sin() * 10.0;
        let ty = 170f64.to_radians().cos() * 10.0;
        let b = pd(0.0, 0.0, -170.0, tx, ty);
        assert!((b.delta_theta - 20f64.to_radians()).abs() < 1e-9);
    }

    #[test]
    fn target_behind_is_pi() {
        let b = pd(0.0, 0.0, 0.0, 0.0, -10.0);
        assert!((b.delta_theta.abs() - PI).abs() < 1e-12);
        assert!(b.delta_theta > -PI && b.delta_theta <= PI);
    }

    #[test]
    fn at_the_target() {
        let b = pd(4.0, 5.0, 33.0, 4.0, 5.0);
        assert_eq!(b.delta_d, 0.0);
        assert_eq!(b.delta_theta, 0.0);
    }
}
