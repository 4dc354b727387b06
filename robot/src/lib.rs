//! Wheeled mobile robot (WMR) simulation after the paper in `shared/seed`:
//! kinematics, distance sensors, position and direction, the fuzzy navigation
//! controller and leader-follower formations. No FMI dependency.
pub mod formation;
pub mod geometry;
pub mod kinematics;
pub mod memory;
pub mod obstacles;
pub mod position;
pub mod reactive;
pub mod sensors;
