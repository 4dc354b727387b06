//! Running scenarios: a [`scenario`] file, the run loop ([`sim`]) with the robots it
//! steps ([`fleet`]) and their formation ([`formation`]), the run's [`metrics`] and
//! its [`output`] (SVG figure, CSV time series).

pub mod fleet;
pub mod formation;
pub mod metrics;
pub mod output;
pub mod scenario;
pub mod sim;

use crate::control::formation::FollowerError;
use crate::vehicle::RobotError;

/// Why a simulation could not be built from a scenario.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A robot could not be built.
    #[error("robot `{robot}`: {source}")]
    Robot {
        /// The robot's name.
        robot: String,
        /// Why.
        source: RobotError,
    },
    /// A follower follows a robot the scenario does not have.
    #[error("robot `{robot}`: follows unknown robot `{follows}`")]
    UnknownLeader {
        /// The follower's name.
        robot: String,
        /// The name it follows.
        follows: String,
    },
    /// A follower's formation role could not be built.
    #[error("robot `{robot}`: {source}")]
    Follower {
        /// The follower's name.
        robot: String,
        /// Why.
        source: FollowerError,
    },
}
