//! Run metrics in the `wmr simulate --json` schema.
//!
//! ```json
//! {"name": "fig15", "reached": true, "time_s": 141.2,
//!  "robots": [{"name": "leader", "reached": true, "collisions": 0,
//!              "min_clearance_cm": 3.1, "path_length_cm": 1387.0,
//!              "final": {"x": -349.0, "y": 97.0, "theta_deg": -80.0}}],
//!  "formation_rms_cm": null}
//! ```
//!
//! `reached` is arrival within 5 cm of the target with no collision; the scenario's
//! `reached` is true when every robot's is. `time_s` is the last robot's arrival time,
//! or the simulated time when some robot did not arrive. `min_clearance_cm` is null
//! when there was nothing to clear; `final` is the last pose, `{x, y}` in cm and
//! `theta_deg` in degrees (the unit is in the key, as in the CSV's `theta_rad`).

use serde::{Deserialize, Serialize};

/// Metrics of one scenario run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Metrics {
    /// Scenario name.
    pub name: String,
    /// Every robot reached its goal without collision.
    pub reached: bool,
    /// Arrival time of the last robot, or the simulated time, s.
    pub time_s: f64,
    /// Per robot, in scenario order.
    pub robots: Vec<RobotMetrics>,
    /// RMS formation error, cm (null for a single robot).
    pub formation_rms_cm: Option<f64>,
    /// Formation details; present only for a run with followers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub formation: Option<crate::control::formation::FormationMetrics>,
}

/// Metrics of one robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotMetrics {
    /// Robot name.
    pub name: String,
    /// Arrived within 5 cm with no collision.
    pub reached: bool,
    /// Collision events (obstacles and robots).
    pub collisions: u32,
    /// Minimum distance from the body's edge to anything, cm.
    pub min_clearance_cm: Option<f64>,
    /// Distance travelled, cm.
    pub path_length_cm: f64,
    /// The last pose.
    #[serde(rename = "final")]
    pub final_pose: FinalPose,
}

/// A robot's last pose in the metrics: position in cm, heading in degrees
/// (from +y, clockwise positive).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FinalPose {
    /// x, cm.
    pub x: f64,
    /// y, cm.
    pub y: f64,
    /// Heading, degrees.
    pub theta_deg: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_has_exactly_the_issue_keys() {
        let m = Metrics {
            name: "x".into(),
            reached: true,
            time_s: 1.5,
            robots: vec![RobotMetrics {
                name: "leader".into(),
                reached: true,
                collisions: 0,
                min_clearance_cm: Some(2.0),
                path_length_cm: 10.0,
                final_pose: FinalPose {
                    x: 1.0,
                    y: 2.0,
                    theta_deg: 3.0,
                },
            }],
            formation_rms_cm: None,
            formation: None,
        };
        let v: serde_json::Value = serde_json::to_value(&m).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut want = vec!["formation_rms_cm", "name", "reached", "robots", "time_s"];
        want.sort();
        let mut got = keys.clone();
        got.sort();
        assert_eq!(got, want);
        let r = v["robots"][0].as_object().unwrap();
        let mut rk: Vec<&str> = r.keys().map(String::as_str).collect();
        rk.sort();
        assert_eq!(
            rk,
            [
                "collisions",
                "final",
                "min_clearance_cm",
                "name",
                "path_length_cm",
                "reached"
            ]
        );
        let f = &v["robots"][0]["final"];
        assert_eq!((f["x"].as_f64(), f["y"].as_f64()), (Some(1.0), Some(2.0)));
        assert_eq!(f["theta_deg"].as_f64(), Some(3.0));
        assert!(v["formation_rms_cm"].is_null());
        let back: Metrics = serde_json::from_value(v).unwrap();
        assert_eq!(back, m);
    }
}
