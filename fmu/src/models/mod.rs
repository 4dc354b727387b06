//! The model adapters: each one declares its variables and maps them onto the
//! `robot` simulation crate (or the FCL engine). No FMI plumbing lives here.

pub mod defaults;
pub mod distance_sensor;
pub mod formation_fmu;
pub mod fuzzy_controller;
pub mod kinematics;
pub mod obstacles;
pub mod position_direction;
pub mod robot_fmu;

use crate::meta::DefaultExperiment;

/// The default experiment shared by the robot models: 0.05 s steps.
pub const ROBOT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 120.0,
    step_size: 0.05,
};
