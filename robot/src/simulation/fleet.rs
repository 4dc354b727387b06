//! The robots a simulation steps: each [`SimRobot`] with its statistics
//! ([`RobotStats`]) and its recorded [`Trace`].

use crate::blocks::kinematics::Pose;
use crate::control::formation::Follower;
use crate::vehicle::{Robot, RobotState, Signals};

/// Arrival tolerance, cm.
pub const ARRIVAL_RADIUS: f64 = 5.0;

/// Per-robot statistics of a run.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RobotStats {
    /// Collision events with segments.
    pub obstacle_collisions: u32,
    /// Collision events with other robots.
    pub robot_collisions: u32,
    /// Whether the body touches something now.
    pub in_contact: bool,
    /// Minimum clearance so far, cm (`INFINITY` when there was nothing to clear).
    pub min_clearance: f64,
    /// Distance travelled, cm.
    pub path_length: f64,
    /// Time of arrival within [`ARRIVAL_RADIUS`], s.
    pub arrived_at: Option<f64>,
}

impl Default for RobotStats {
    fn default() -> Self {
        RobotStats {
            obstacle_collisions: 0,
            robot_collisions: 0,
            in_contact: false,
            min_clearance: f64::INFINITY,
            path_length: 0.0,
            arrived_at: None,
        }
    }
}

impl RobotStats {
    /// All collision events.
    pub fn collisions(&self) -> u32 {
        self.obstacle_collisions + self.robot_collisions
    }
}

/// The columns of a trace: `t, x, y, theta_rad, e1..en, delta_d, delta_theta_rad, v_l, v_r`,
/// then the memory outputs `m1..mn`.
pub fn trace_columns(n_rays: usize) -> Vec<String> {
    let mut c: Vec<String> = ["t", "x", "y", "theta_rad"]
        .iter()
        .map(ToString::to_string)
        .collect();
    c.extend((1..=n_rays).map(|i| format!("e{i}")));
    c.extend(
        ["delta_d", "delta_theta_rad", "v_l", "v_r"]
            .iter()
            .map(ToString::to_string),
    );
    c.extend((1..=n_rays).map(|i| format!("m{i}")));
    c
}

/// A recorded time series, one row per step (flat, row-major).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// Column names, see [`trace_columns`].
    pub columns: Vec<String>,
    /// Row-major values.
    pub values: Vec<f64>,
}

impl Trace {
    /// The rows.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.values.chunks(self.columns.len().max(1))
    }

    pub(crate) fn push(&mut self, t: f64, pose: &Pose, sig: &Signals) {
        self.values.extend([t, pose.x, pose.y, pose.theta]);
        self.values.extend_from_slice(&sig.raw);
        self.values.extend([
            sig.bearing.delta_d,
            sig.bearing.delta_theta,
            sig.v_left,
            sig.v_right,
        ]);
        self.values.extend_from_slice(&sig.memory);
    }
}

/// One robot in a simulation.
#[derive(Debug)]
pub struct SimRobot {
    /// Name from the scenario.
    pub name: String,
    /// Start pose.
    pub start: Pose,
    /// The robot (parameters and controller).
    pub robot: Robot,
    /// Its state.
    pub state: RobotState,
    /// Where it is going, cm.
    pub target: [f64; 2],
    /// Statistics so far.
    pub stats: RobotStats,
    /// Signals of the last step.
    pub signals: Signals,
    /// The recorded trace (when recording).
    pub trace: Option<Trace>,
    /// The formation role of a follower (see [`crate::simulation::formation`]).
    pub follower: Option<Follower>,
}
