//! Wheeled mobile robot (WMR) simulation after the paper in `shared/seed`:
//! kinematics, distance sensors, position and direction, the fuzzy navigation
//! controller and leader-follower formations. No FMI dependency.
