//! Wheeled mobile robot (WMR) simulation after the paper in `shared/seed`:
//! kinematics, distance sensors, position and direction, the fuzzy navigation
//! controller and leader-follower formations. No FMI dependency.

pub mod formation;
pub mod controller;
pub mod csv;
pub mod geometry;
pub mod kinematics;
pub mod memory;
pub mod metrics;
pub mod obstacles;
pub mod position;
pub mod reactive;
pub mod robot;
pub mod scenario;
pub mod sensors;
pub mod sim;
pub mod svg;
