//! Wheeled mobile robot (WMR) simulation after the paper in `shared/seed`:
//! kinematics, distance sensors, position and direction, the fuzzy navigation
//! controller and leader-follower formations. No FMI dependency.
//!
//! The blocks of the paper's fig. 1 are separate modules with small, serializable
//! state and pure step functions: [`kinematics`] (WMRD), [`sensors`] (DS, over an
//! [`obstacles::ObstacleMap`]), [`position`] (P&D), [`memory`] (this model's sensor
//! memory), [`controller`] (the fuzzy controller of `rules/navigation.fcl`, or the
//! [`reactive`] baseline). [`robot::Robot`] chains them; [`sim::Simulation`] runs a
//! [`scenario::Scenario`] and reports [`metrics::Metrics`], a [`svg`] figure and a
//! [`csv`] time series. Conventions and deviations from the paper: `docs/robot.md`.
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
//! let scenario = robot::scenario::Scenario::parse(text, "demo.toml", None).unwrap();
//! let metrics = robot::sim::Simulation::new(&scenario, false).unwrap().run();
//! assert!(metrics.reached, "{metrics:?}");
//! ```

pub mod controller;
pub mod csv;
pub mod fields;
pub mod formation;
pub mod geometry;
pub mod kinematics;
pub mod memory;
pub mod metrics;
pub mod obstacles;
pub mod position;
pub mod reactive;
pub mod reflex;
pub mod robot;
pub mod scenario;
pub mod sensors;
pub mod sim;
pub mod svg;
