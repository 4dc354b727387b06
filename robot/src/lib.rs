//! Wheeled mobile robot (WMR) simulation after the paper in `shared/seed`:
//! kinematics, distance sensors, position and direction, the fuzzy navigation
//! controller and leader-follower formations. No FMI dependency.
//!
//! The folders follow the paper's fig. 1, and dependencies run one way, from the
//! world up to the simulation:
//!
//! * [`world`]: what the robot moves in: [`world::geometry`], the segment
//!   [`world::obstacles`] and random obstacle [`world::fields`];
//! * [`blocks`]: the paper's blocks with small, serializable state and pure step
//!   functions: [`blocks::kinematics`] (WMRD), [`blocks::sensors`] (DS, a
//!   [`blocks::sensors::SensorSet`] of rays) and [`blocks::position`] (P&D);
//! * [`control`]: the controllers: [`control::fuzzy`] (the fuzzy controller of
//!   `rules/navigation.fcl`), the [`control::reactive`] baseline, this model's
//!   [`control::memory`] and [`control::reflex`], and the leader-follower
//!   [`control::formation`] controllers;
//! * [`vehicle`]: [`vehicle::Robot`] chains the blocks and a controller;
//! * [`simulation`]: [`simulation::sim::Simulation`] runs a
//!   [`simulation::scenario::Scenario`] (and its formation) and reports
//!   [`simulation::metrics::Metrics`], an SVG figure and a CSV time series
//!   ([`simulation::output`]).
//!
//! [`error`] holds the parameter error every block and controller reports, and
//! [`rng`] the one seeded generator. Conventions and deviations from the paper:
//! `docs/robot.md`.
//!
//! ```
//! let text = r#"
//! name = "demo"
//! dt = 0.05
//! t_max = 120.0
//! target = [0.0, 150.0]
//! obstacles = [[-40.0, 70.0, 40.0, 75.0]]
//! [[robots]]
//! name = "leader"
//! start = [0.0, 0.0, 0.0]
//! "#;
//! let scenario = robot::simulation::scenario::Scenario::parse(text, "demo.toml", None).unwrap();
//! let metrics = robot::simulation::sim::Simulation::new(&scenario, false).unwrap().run();
//! assert!(metrics.reached, "{metrics:?}");
//! ```

pub mod blocks;
pub mod control;
pub mod error;
pub mod rng;
pub mod simulation;
pub mod vehicle;
pub mod world;
