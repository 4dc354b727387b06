//! The formation reference point of equation (5).
//!
//! A follower's slot is fixed in the frame of the robot it follows: at distance
//! `d` and bearing `β` measured from that robot's heading, with the paper's
//! heading convention (θ from +y, clockwise positive, direction `(sin θ, cos θ)`):
//!
//! ```text
//! x_ref = d·sin(θ_l + β) + x_l
//! y_ref = d·cos(θ_l + β) + y_l
//! ```
//!
//! The paper uses d = 50 cm and β = 5π/6 (150°): behind the leader and to its right.

use crate::error::ParamError;

/// Where a follower sits relative to the robot it follows.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Offset {
    /// Distance `d` from the followed robot's centre, in cm (non-negative).
    pub distance_cm: f64,
    /// Bearing `β` from the followed robot's heading, in radians (clockwise positive).
    pub bearing_rad: f64,
}

impl Offset {
    /// The paper's slot: 50 cm at 150°.
    pub const PAPER: Offset = Offset {
        distance_cm: 50.0,
        bearing_rad: 5.0 * std::f64::consts::PI / 6.0,
    };

    /// Builds an offset from the scenario form `[distance_cm, bearing_deg]`.
    pub fn from_cm_deg(distance_cm: f64, bearing_deg: f64) -> Result<Offset, ParamError> {
        if !distance_cm.is_finite() || distance_cm < 0.0 {
            return Err(ParamError::out_of_range(
                "offset distance",
                "a finite number >= 0 cm",
                distance_cm,
            ));
        }
        if !bearing_deg.is_finite() {
            return Err(ParamError::out_of_range(
                "offset bearing",
                "a finite number of degrees",
                bearing_deg,
            ));
        }
        Ok(Offset {
            distance_cm,
            bearing_rad: bearing_deg.to_radians(),
        })
    }

    /// The bearing in degrees.
    pub fn bearing_deg(&self) -> f64 {
        self.bearing_rad.to_degrees()
    }

    /// How far the slot lies behind the followed robot along its heading, cm:
    /// `−d·cos β` (43.3 cm for the paper's slot; negative for a slot ahead).
    pub fn along_track_lag_cm(&self) -> f64 {
        -self.distance_cm * self.bearing_rad.cos()
    }
}

/// Equation (5): the reference point `[x_ref, y_ref]` for a follower with `offset`
/// behind a robot at `(x_l, y_l)` with heading `theta_l` (radians).
pub fn reference_point(x_l: f64, y_l: f64, theta_l: f64, offset: Offset) -> [f64; 2] {
    let a = theta_l + offset.bearing_rad;
    [
        offset.distance_cm * a.sin() + x_l,
        offset.distance_cm * a.cos() + y_l,
    ]
}

/// The velocity `[ẋ_ref, ẏ_ref]` of the reference point when the followed robot
/// moves at speed `v` (cm/s) and turns at `omega` (rad/s, clockwise positive).
///
/// Differentiating eq. (5): the slot moves with the robot plus the rotation of the
/// offset arm. Useful as a feed-forward and to see why sharp leader turns make the
/// slot outrun any follower (at 50 cm, 1 rad/s adds 50 cm/s).
pub fn reference_velocity(theta_l: f64, v: f64, omega: f64, offset: Offset) -> [f64; 2] {
    let a = theta_l + offset.bearing_rad;
    [
        v * theta_l.sin() + offset.distance_cm * omega * a.cos(),
        v * theta_l.cos() - offset.distance_cm * omega * a.sin(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn close(a: [f64; 2], b: [f64; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9
    }

    #[test]
    fn paper_slot_with_leader_facing_plus_y() {
        // θ_l = 0: sin(150°) = 0.5, cos(150°) = -√3/2.
        let r = reference_point(0.0, 0.0, 0.0, Offset::PAPER);
        assert!(close(r, [25.0, -25.0 * 3f64.sqrt()]), "{r:?}");
    }

    #[test]
    fn slot_rotates_and_translates_with_the_leader() {
        // Leader at (100, -40) facing +x (θ = 90°): the slot is at 240° from +y,
        // i.e. behind (−x) and to the right (−y) of the leader.
        let r = reference_point(100.0, -40.0, FRAC_PI_2, Offset::PAPER);
        let a = 240f64.to_radians();
        assert!(close(r, [100.0 + 50.0 * a.sin(), -40.0 + 50.0 * a.cos()]));
        assert!(r[0] < 100.0 && r[1] < -40.0);
        // Distance to the leader is d whatever the pose.
        for k in 0..12 {
            let th = k as f64 * 0.7 - 3.0;
            let r = reference_point(3.0, 4.0, th, Offset::PAPER);
            assert!(((r[0] - 3.0).hypot(r[1] - 4.0) - 50.0).abs() < 1e-9);
        }
    }

    #[test]
    fn column_and_side_offsets() {
        let behind = Offset::from_cm_deg(60.0, 180.0).unwrap();
        assert!(close(reference_point(0.0, 0.0, 0.0, behind), [0.0, -60.0]));
        let left = Offset::from_cm_deg(40.0, -90.0).unwrap();
        assert!(close(reference_point(0.0, 0.0, 0.0, left), [-40.0, 0.0]));
        let left_facing_left = reference_point(0.0, 0.0, -FRAC_PI_2, left);
        assert!(close(left_facing_left, [0.0, -40.0]));
        let zero = Offset::from_cm_deg(0.0, 33.0).unwrap();
        assert!(close(reference_point(7.0, 8.0, PI, zero), [7.0, 8.0]));
    }

    #[test]
    fn along_track_lag() {
        assert!((Offset::PAPER.along_track_lag_cm() - 25.0 * 3f64.sqrt()).abs() < 1e-9);
        let column = Offset::from_cm_deg(40.0, 180.0).unwrap();
        assert!((column.along_track_lag_cm() - 40.0).abs() < 1e-9);
        let ahead = Offset::from_cm_deg(40.0, 45.0).unwrap();
        assert!(ahead.along_track_lag_cm() < 0.0);
    }

    #[test]
    fn bad_offsets_are_errors() {
        assert!(Offset::from_cm_deg(-1.0, 0.0).is_err());
        assert!(Offset::from_cm_deg(f64::NAN, 0.0).is_err());
        assert!(Offset::from_cm_deg(10.0, f64::INFINITY).is_err());
        assert!(
            (Offset::from_cm_deg(50.0, 150.0).unwrap().bearing_rad - Offset::PAPER.bearing_rad)
                .abs()
                < 1e-15
        );
    }

    #[test]
    fn reference_velocity_matches_finite_difference() {
        let (v, w) = (12.0, 0.4);
        let h = 1e-6;
        for k in 0..8 {
            let th = k as f64 * 0.9 - 3.0;
            // Leader moves along its heading and turns.
            let p0 = reference_point(0.0, 0.0, th, Offset::PAPER);
            let p1 = reference_point(
                v * h * th.sin(),
                v * h * th.cos(),
                th + w * h,
                Offset::PAPER,
            );
            let fd = [(p1[0] - p0[0]) / h, (p1[1] - p0[1]) / h];
            let an = reference_velocity(th, v, w, Offset::PAPER);
            assert!((fd[0] - an[0]).abs() < 1e-4 && (fd[1] - an[1]).abs() < 1e-4);
        }
    }
}
