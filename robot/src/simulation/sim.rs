//! The run loop: robots stepping together in one obstacle map.
//!
//! Every step, each robot senses the obstacles and the other robots' bodies (as
//! they were at the step's start, so the result does not depend on robot order),
//! then all move. After the move the loop updates each robot's statistics:
//!
//! * **clearance**: distance from the body's edge to the nearest segment or other
//!   body; its minimum over the run is `min_clearance_cm`;
//! * **collisions**: the body touching a segment or another body (clearance ≤ 0),
//!   counted as events: a contact that lasts several steps counts once. The model
//!   has no contact forces: a colliding robot is not stopped;
//! * **path length**: the sum of the step chords;
//! * **arrival**: the first time the centre is within [`ARRIVAL_RADIUS`] of the target
//!   (a follower: of its slot, once the leader has stopped; see
//!   [`crate::simulation::formation`], which also chooses each follower's controller).
//!
//! The run ends when every robot has arrived, or at `t_max`.
//!
//! A step is one control period of `dt`, and can be taken in parts (what an FMU
//! does when its master's communication point falls inside a period):
//! [`Simulation::begin_period`] runs the sensing and the controllers and holds
//! their wheel speeds, [`Simulation::advance_within`] moves the robots part of
//! the way along the held arcs, and [`Simulation::end_period`] completes the
//! period from its start pose, so a step taken in parts ends bit-identical to
//! [`Simulation::step`].

use super::fleet::{trace_columns, RobotStats, SimRobot, Trace, ARRIVAL_RADIUS};
use super::formation;
use super::metrics::{FinalPose, Metrics, RobotMetrics};
use super::scenario::{RobotSpec, Scenario};
use super::SimError;
use crate::blocks::kinematics::Pose;
use crate::control::formation::Broadcast;
use crate::vehicle::{Robot, RobotError};
use crate::world::geometry::Disc;
use crate::world::obstacles::ObstacleMap;

/// A running simulation.
#[derive(Debug)]
pub struct Simulation {
    /// Scenario name.
    pub name: String,
    /// The obstacles.
    pub map: ObstacleMap,
    /// Step size, s.
    pub dt: f64,
    /// Time limit, s.
    pub t_max: f64,
    /// Current time, s.
    pub t: f64,
    /// Steps taken.
    pub steps: u64,
    /// The robots.
    pub robots: Vec<SimRobot>,
    /// The control period in progress: begun ([`Simulation::begin_period`]) and
    /// not yet ended. `None` between steps.
    pub period: Option<Period>,
    discs: Vec<Disc>,
    packets: Vec<Broadcast>,
}

/// A control period in progress: each robot's command, held over the period.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Period {
    /// Seconds of the period already integrated (`0 ..= dt`).
    pub elapsed: f64,
    /// Per robot, in the simulation's order.
    pub robots: Vec<Held>,
}

/// One robot's part of a [`Period`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Held {
    /// The pose at the period's start.
    pub start: Pose,
    /// The held left wheel speed, cm/s.
    pub v_left: f64,
    /// The held right wheel speed, cm/s.
    pub v_right: f64,
}

impl Simulation {
    /// Builds a simulation of `scenario`; with `record`, every step is traced.
    pub fn new(scenario: &Scenario, record: bool) -> Result<Simulation, SimError> {
        Simulation::with_builder(scenario, record, |spec| Robot::new(spec.config.clone()))
    }

    /// Like [`Simulation::new`], with `build` making each robot from its spec (to
    /// swap in another controller).
    pub fn with_builder(
        scenario: &Scenario,
        record: bool,
        mut build: impl FnMut(&RobotSpec) -> Result<Robot, RobotError>,
    ) -> Result<Simulation, SimError> {
        let mut robots = Vec::with_capacity(scenario.robots.len());
        for spec in &scenario.robots {
            let robot = build(spec).map_err(|source| SimError::Robot {
                robot: spec.name.clone(),
                source,
            })?;
            let state = robot.initial_state(spec.start);
            let trace = record.then(|| Trace {
                columns: trace_columns(spec.config.sensors.count()),
                values: Vec::new(),
            });
            robots.push(SimRobot {
                name: spec.name.clone(),
                start: spec.start,
                signals: robot.signals(),
                robot,
                state,
                target: scenario.target,
                stats: RobotStats::default(),
                trace,
                follower: None,
            });
        }
        formation::attach(scenario, &mut robots)?;
        let mut sim = Simulation {
            name: scenario.name.clone(),
            map: ObstacleMap::new(scenario.obstacles.clone()),
            dt: scenario.dt,
            t_max: scenario.t_max,
            t: 0.0,
            steps: 0,
            period: None,
            discs: Vec::with_capacity(robots.len()),
            packets: Vec::with_capacity(robots.len()),
            robots,
        };
        sim.update_stats();
        Ok(sim)
    }

    /// Whether every robot has arrived.
    pub fn all_arrived(&self) -> bool {
        self.robots.iter().all(|r| r.stats.arrived_at.is_some())
    }

    /// Whether the run is over (all arrived, or the time limit reached).
    pub fn finished(&self) -> bool {
        self.all_arrived() || self.t >= self.t_max - 1e-9 * self.dt
    }

    /// Advances every robot by one step: [`Simulation::begin_period`] then
    /// [`Simulation::end_period`].
    pub fn step(&mut self) {
        self.begin_period();
        self.end_period();
    }

    /// Starts a step (a control period): every robot senses, runs its controller
    /// and holds the wheel speeds it chose, at the current time. The robots do not
    /// move yet. Does nothing while a period is already in progress.
    pub fn begin_period(&mut self) {
        if self.period.is_some() {
            return;
        }
        self.discs.clear();
        self.discs
            .extend(self.robots.iter().map(|r| r.robot.body(&r.state)));
        formation::broadcasts(self.t, self.steps, &self.robots, &mut self.packets);
        let mut held = Vec::with_capacity(self.robots.len());
        for (i, r) in self.robots.iter_mut().enumerate() {
            if let Some(f) = &mut r.follower {
                r.target = f.receive(self.t, self.packets[f.followed()], &r.state.pose);
            }
            let others: &[Disc] = if self.discs.len() > 1 {
                // Every disc but this robot's own: swap it to the end temporarily.
                let last = self.discs.len() - 1;
                self.discs.swap(i, last);
                &self.discs[..last]
            } else {
                &[]
            };
            let (vl, vr) =
                r.robot
                    .control(&mut r.state, &self.map, others, r.target, &mut r.signals);
            if self.discs.len() > 1 {
                let last = self.discs.len() - 1;
                self.discs.swap(i, last);
            }
            let (vl, vr) = formation::select(r, vl, vr, self.dt);
            if let Some(trace) = &mut r.trace {
                trace.push(self.t, &r.state.pose, &r.signals);
            }
            held.push(Held {
                start: r.state.pose,
                v_left: vl,
                v_right: vr,
            });
        }
        self.period = Some(Period {
            elapsed: 0.0,
            robots: held,
        });
    }

    /// Moves every robot to `elapsed` seconds (`0 <= elapsed <= dt`) into the
    /// period in progress, along the exact arc of its held wheel speeds from the
    /// period's start pose; statistics and controllers are untouched. Does nothing
    /// when no period is in progress.
    pub fn advance_within(&mut self, elapsed: f64) {
        let Some(period) = &mut self.period else {
            return;
        };
        let elapsed = elapsed.clamp(0.0, self.dt);
        period.elapsed = elapsed;
        for (r, h) in self.robots.iter_mut().zip(&period.robots) {
            let k = &r.robot.config().kinematics;
            r.state.pose = k.step(&h.start, h.v_left, h.v_right, elapsed);
        }
    }

    /// Ends the period in progress (beginning one first if none is): every robot
    /// moves the whole `dt` from the period's start pose, the time advances to
    /// `steps · dt`, and the statistics are updated.
    pub fn end_period(&mut self) {
        self.begin_period();
        let Some(period) = self.period.take() else {
            return;
        };
        for (r, h) in self.robots.iter_mut().zip(&period.robots) {
            r.state.pose = h.start;
            let before = r.state.pose.position();
            r.robot.advance(&mut r.state, h.v_left, h.v_right, self.dt);
            r.stats.path_length += (r.state.pose.position() - before).norm();
        }
        self.steps += 1;
        self.t = self.steps as f64 * self.dt;
        self.update_stats();
    }

    fn update_stats(&mut self) {
        for i in 0..self.robots.len() {
            let p = self.robots[i].state.pose.position();
            let radius = self.robots[i].robot.config().kinematics.radius;
            let wall = self.map.nearest_distance(p) - radius;
            let mut other = f64::INFINITY;
            for (j, o) in self.robots.iter().enumerate() {
                if j != i {
                    let d = (o.state.pose.position() - p).norm()
                        - radius
                        - o.robot.config().kinematics.radius;
                    other = other.min(d);
                }
            }
            let r = &mut self.robots[i];
            let s = &mut r.stats;
            let touching_wall = wall <= 0.0;
            let touching_robot = other <= 0.0;
            if !s.in_contact {
                if touching_wall {
                    s.obstacle_collisions += 1;
                }
                if touching_robot {
                    s.robot_collisions += 1;
                }
            }
            s.in_contact = touching_wall || touching_robot;
            s.min_clearance = s.min_clearance.min(wall).min(other);
            if s.arrived_at.is_none() && r.follower.is_none() {
                let d = (p - nalgebra::Point2::new(r.target[0], r.target[1])).norm();
                if d <= ARRIVAL_RADIUS {
                    s.arrived_at = Some(self.t);
                }
            }
        }
        formation::observe(self.t, &mut self.robots);
    }

    /// Runs to the end and returns the metrics.
    pub fn run(&mut self) -> Metrics {
        while !self.finished() {
            self.step();
        }
        self.metrics()
    }

    /// The metrics of the run so far.
    pub fn metrics(&self) -> Metrics {
        let robots: Vec<RobotMetrics> = self
            .robots
            .iter()
            .map(|r| {
                let p = r.state.pose;
                RobotMetrics {
                    name: r.name.clone(),
                    reached: r.stats.arrived_at.is_some() && r.stats.collisions() == 0,
                    collisions: r.stats.collisions(),
                    min_clearance_cm: r
                        .stats
                        .min_clearance
                        .is_finite()
                        .then_some(r.stats.min_clearance),
                    path_length_cm: r.stats.path_length,
                    final_pose: FinalPose {
                        x: p.x,
                        y: p.y,
                        theta_deg: p.theta.to_degrees(),
                    },
                }
            })
            .collect();
        let time_s = if self.all_arrived() {
            self.robots
                .iter()
                .filter_map(|r| r.stats.arrived_at)
                .fold(0.0, f64::max)
        } else {
            self.t
        };
        let formation = formation::metrics(&self.robots);
        Metrics {
            name: self.name.clone(),
            reached: robots.iter().all(|r| r.reached),
            time_s,
            robots,
            formation_rms_cm: formation.as_ref().and_then(|f| f.rms_cm),
            formation,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(text: &str) -> Scenario {
        Scenario::parse(text, "t.toml", None).unwrap()
    }

    #[test]
    fn a_lasting_contact_counts_once() {
        // The robot starts with its body over a wall and sits there (target here).
        let s = scenario(
            "name = \"c\"\ndt = 0.1\nt_max = 2.0\ntarget = [0.0, 0.0]\nobstacles = [[-10.0, 3.0, 10.0, 3.0]]\n[[robots]]\nname = \"r\"\nstart = [0.0, 0.0, 0.0]\n",
        );
        let mut sim = Simulation::new(&s, false).unwrap();
        for _ in 0..10 {
            sim.step();
        }
        let st = &sim.robots[0].stats;
        assert_eq!(st.obstacle_collisions, 1);
        assert!(st.min_clearance <= -2.0 + 1e-9, "{}", st.min_clearance);
        let m = sim.metrics();
        assert!(
            !m.reached && !m.robots[0].reached,
            "a collision spoils arrival"
        );
        assert_eq!(m.robots[0].collisions, 1);
    }

    #[test]
    fn arrival_ends_the_run_and_records_the_path() {
        let s = scenario(
            "name = \"a\"\ndt = 0.05\nt_max = 100.0\ntarget = [0.0, 100.0]\n[[robots]]\nname = \"r\"\nstart = [0.0, 0.0, 0.0]\n",
        );
        let mut sim = Simulation::new(&s, true).unwrap();
        let m = sim.run();
        assert!(m.reached, "{m:?}");
        assert!(m.time_s > 5.0 && m.time_s < 20.0, "{}", m.time_s);
        let r = &m.robots[0];
        assert!(
            (r.path_length_cm - 95.0).abs() < 1.0,
            "{}",
            r.path_length_cm
        );
        assert_eq!(r.min_clearance_cm, None, "nothing to clear");
        let trace = sim.robots[0].trace.as_ref().unwrap();
        assert_eq!(trace.rows().count() as u64, sim.steps);
        assert_eq!(trace.columns[..4], ["t", "x", "y", "theta_rad"]);
    }

    #[test]
    fn robots_see_and_touch_each_other() {
        // Two robots facing each other, 40 cm apart, targets behind each other.
        let s = scenario(
            "name = \"two\"\ndt = 0.05\nt_max = 0.05\ntarget = [0.0, 300.0]\n[[robots]]\nname = \"a\"\nstart = [0.0, 0.0, 0.0]\n[[robots]]\nname = \"b\"\nstart = [0.0, 20.0, 180.0]\n",
        );
        let mut sim = Simulation::new(&s, false).unwrap();
        sim.step();
        // a's front ray sees b's disc at 20 − 5 = 15 cm, and b sees a.
        assert!((sim.robots[0].signals.raw[1] - 15.0).abs() < 1e-9);
        assert!((sim.robots[1].signals.raw[1] - 15.0).abs() < 1e-9);
        assert_eq!(sim.robots[0].stats.robot_collisions, 0);
        let s = scenario(
            "name = \"two\"\ndt = 0.05\nt_max = 0.05\ntarget = [0.0, 300.0]\n[[robots]]\nname = \"a\"\nstart = [0.0, 0.0, 0.0]\n[[robots]]\nname = \"b\"\nstart = [0.0, 9.0, 180.0]\n",
        );
        let sim = Simulation::new(&s, false).unwrap();
        assert_eq!(sim.robots[0].stats.robot_collisions, 1);
        assert_eq!(sim.robots[1].stats.robot_collisions, 1);
    }
}
