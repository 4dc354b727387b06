//! The saved state of a `robot::sim::Simulation`: what changes while it runs
//! (time, the control period in progress, and per robot its state, statistics,
//! signals, target and follower memory). A snapshot has the same size at any simulated time and is restored
//! into a simulation freshly built from the same parameters, without replaying.

use crate::model::StateError;
use robot::control::formation::follower::FollowerMemory;
use robot::simulation::fleet::RobotStats;
use robot::simulation::sim::{Period, Simulation};
use robot::vehicle::{RobotState, Signals};
use serde::{Deserialize, Serialize};

/// One robot's saved state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RobotSnap {
    state: RobotState,
    stats: RobotStats,
    signals: Signals,
    target: [f64; 2],
    follower: Option<FollowerMemory>,
}

/// The simulation's saved state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SimSnap {
    t: f64,
    steps: u64,
    robots: Vec<RobotSnap>,
    /// The control period in progress (a communication point inside a period).
    #[serde(default)]
    period: Option<Period>,
}

/// Saves what changes over time in `sim`.
pub fn save_sim(sim: &Simulation) -> SimSnap {
    SimSnap {
        t: sim.t,
        steps: sim.steps,
        period: sim.period.clone(),
        robots: sim
            .robots
            .iter()
            .map(|r| RobotSnap {
                state: r.state.clone(),
                stats: r.stats.clone(),
                signals: r.signals.clone(),
                target: r.target,
                follower: r
                    .follower
                    .as_ref()
                    .map(robot::control::formation::Follower::memory),
            })
            .collect(),
    }
}

/// Restores a [`save_sim`] snapshot into a simulation of the same scenario.
pub fn load_sim(sim: &mut Simulation, snap: SimSnap) -> Result<(), StateError> {
    if snap.robots.len() != sim.robots.len() {
        return Err(StateError::Robots {
            found: snap.robots.len(),
            expected: sim.robots.len(),
        });
    }
    if let Some(p) = &snap.period {
        if p.robots.len() != sim.robots.len() {
            return Err(StateError::Robots {
                found: p.robots.len(),
                expected: sim.robots.len(),
            });
        }
    }
    sim.t = snap.t;
    sim.steps = snap.steps;
    sim.period = snap.period;
    for (r, s) in sim.robots.iter_mut().zip(snap.robots) {
        r.state = s.state;
        r.stats = s.stats;
        r.signals = s.signals;
        r.target = s.target;
        if let (Some(f), Some(m)) = (r.follower.as_mut(), s.follower) {
            f.restore_memory(m);
        }
    }
    Ok(())
}
