//! The model adapters: each one declares its variables in one table and maps
//! them onto the `robot` simulation crate (or the FCL engine). No FMI plumbing
//! lives here.

pub mod defaults;
pub mod distance_sensor;
pub mod formation_fmu;
pub mod fuzzy_controller;
pub mod kinematics;
pub mod memory_vars;
pub mod obstacles;
pub mod periodic;
pub mod position_direction;
pub mod robot_fmu;
pub mod rules;
pub mod sim_state;
