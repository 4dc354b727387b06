//! `Robot`: the complete WMR (sensors → memory → P&D → fuzzy navigation →
//! kinematics), stepped by the same `robot::simulation::sim::Simulation` that `wmr simulate`
//! runs, so both give the same trajectory.
//!
//! The controller runs at the fixed `control_period` whatever the master's
//! communication step (see [`super::periodic`]); `target_x`, `target_y` are
//! inputs, read at each period's start.
//!
//! Timing of the outputs at a communication point t: the pose (`x`, `y`,
//! `theta`) is at t (inside a control period: on the held arc); `arrived`,
//! `arrival_time`, `collisions`, `min_clearance` and `path_length` are at the
//! last period boundary at or before t; the signals (`e_*`, `m_*`, `delta_*`,
//! `v_*`, `dx`, `dy`, `dtheta`) are those of the control period that contains t
//! (or ended at t), sensed at its start, exactly the row of the `wmr simulate`
//! trace for that step. Before the first step they are sensed at the start pose
//! with the wheels at rest. After arrival the robot stands still and the wheel
//! speeds and rates read 0.

use super::defaults::{fig16, RULES_FILE};
use super::memory_vars::{self, memory_params, FRONT_HOLD_DOC, RELEASE_DOC, SIDE_HOLD_DOC};
use super::obstacles;
use super::periodic::{advance, check_period};
use super::rules::load_rules;
use super::sim_state::{load_sim, save_sim, SimSnap};
use crate::meta::info::{DefaultExperiment, ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::meta::types::Value;
use crate::model::{Context, Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose};
use robot::blocks::position::position_direction;
use robot::blocks::sensors::SensorSet;
use robot::control::fuzzy::NAVIGATION_FCL;
use robot::control::reflex::ReflexParams;
use robot::simulation::fleet::SimRobot;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::vehicle::{ControllerSpec, RobotConfig};
use std::path::PathBuf;

fn start_pose() -> Pose {
    fig16().robots.first().map(|r| r.start).unwrap_or_default()
}
fn x0() -> Value {
    Value::Real(start_pose().x)
}
fn y0() -> Value {
    Value::Real(start_pose().y)
}
fn theta0() -> Value {
    Value::Real(start_pose().theta)
}
fn target_x() -> Value {
    Value::Real(fig16().target[0])
}
fn target_y() -> Value {
    Value::Real(fig16().target[1])
}
fn wheel_base() -> Value {
    Value::Real(KinematicsParams::default().wheel_base)
}
fn radius() -> Value {
    Value::Real(KinematicsParams::default().radius)
}
fn max_wheel_speed() -> Value {
    Value::Real(KinematicsParams::default().max_wheel_speed)
}
fn control_period() -> Value {
    Value::Real(fig16().dt)
}
fn sensor_range() -> Value {
    Value::Real(SensorSet::default().reach())
}
fn obstacles_fig16() -> Value {
    Value::String(obstacles::format(&fig16().obstacles))
}

/// Description of `control_period` (Robot and Formation).
pub const CONTROL_PERIOD_DOC: &str = "Fixed period of the controller (the scenario dt); a communication step advances in whole periods, and a communication point inside one integrates the held wheel speeds up to it";

/// Description of `arrival_time` (Robot and Formation).
pub const ARRIVAL_TIME_DOC: &str = "Simulated time of arrival, a multiple of control_period whatever the communication step; -1 until arrived is true";

/// `arrival_time` of `r`: the time of arrival, or -1 before it.
pub fn arrival_time(r: &SimRobot) -> f64 {
    r.stats.arrived_at.unwrap_or(-1.0)
}

/// A ray group (left, front, right) of `readings`.
fn group(r: &SimRobot, readings: &[f64], i: usize) -> f64 {
    r.robot.config().sensors.group(readings)[i]
}

crate::variables! {
    /// The model's variables, in value-reference order: defaults are fig 16 and
    /// the robot crate's defaults.
    pub static VARIABLES: [VarDecl<SimRobot>], vr {
        X0 = parameter("x0", Start::Computed(x0)).unit("cm").doc("Start x"),
        Y0 = parameter("y0", Start::Computed(y0)).unit("cm").doc("Start y"),
        THETA0 = parameter("theta0", Start::Computed(theta0)).unit("rad").doc("Start heading, from +y, clockwise positive"),
        TARGET_X = input("target_x", Start::Computed(target_x)).unit("cm").doc("Target x (read at each control period's start, so a master can move it)"),
        TARGET_Y = input("target_y", Start::Computed(target_y)).unit("cm").doc("Target y (read at each control period's start)"),
        WHEEL_BASE = parameter("wheel_base", Start::Computed(wheel_base)).unit("cm").doc("Distance between the wheels, l"),
        RADIUS = parameter("radius", Start::Computed(radius)).unit("cm").doc("Body radius (collisions)"),
        SENSOR_RANGE = parameter("sensor_range", Start::Computed(sensor_range)).unit("cm").doc("Ray range"),
        OBSTACLES = string_parameter("obstacles", obstacles_fig16).format(crate::meta::TextFormat::Obstacles).doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 16)"),
        RULES = parameter("rules", Start::String(RULES_FILE)).doc("Navigation rules: FCL text, or a file name (relative names are in resources/)"),
        MAX_WHEEL_SPEED = parameter("max_wheel_speed", Start::Computed(max_wheel_speed)).unit("cm/s").doc("Wheel speeds are clamped to plus or minus this"),
        SIDE_HOLD = parameter("side_hold", Start::Computed(memory_vars::side_hold)).unit("cm").doc(SIDE_HOLD_DOC),
        FRONT_HOLD = parameter("front_hold", Start::Computed(memory_vars::front_hold)).unit("cm").doc(FRONT_HOLD_DOC),
        RELEASE = parameter("release", Start::Computed(memory_vars::release)).doc(RELEASE_DOC),
        CONTROL_PERIOD = parameter("control_period", Start::Computed(control_period)).unit("s").doc(CONTROL_PERIOD_DOC),
        X = real("x", |r| r.state.pose.x).unit("cm").doc("Position x"),
        Y = real("y", |r| r.state.pose.y).unit("cm").doc("Position y"),
        THETA = real("theta", |r| r.state.pose.theta).unit("rad").doc("Heading, from +y, clockwise positive, in (-pi, pi]"),
        DX = real("dx", |r| r.signals.rates.dx).unit("cm/s").doc("dx/dt during the last step"),
        DY = real("dy", |r| r.signals.rates.dy).unit("cm/s").doc("dy/dt during the last step"),
        DTHETA = real("dtheta", |r| r.signals.rates.dtheta).unit("rad/s").doc("dtheta/dt = (v_left - v_right)/wheel_base during the last step"),
        E_LEFT = real("e_left", |r| group(r, &r.signals.raw, 0)).unit("cm").doc("Live left ray (theta - 30 deg) at the last step's start"),
        E_FRONT = real("e_front", |r| group(r, &r.signals.raw, 1)).unit("cm").doc("Live front ray at the last step's start"),
        E_RIGHT = real("e_right", |r| group(r, &r.signals.raw, 2)).unit("cm").doc("Live right ray (theta + 30 deg) at the last step's start"),
        M_LEFT = real("m_left", |r| group(r, &r.signals.memory, 0)).unit("cm").doc("Left reading after the sensor memory (controller input)"),
        M_FRONT = real("m_front", |r| group(r, &r.signals.memory, 1)).unit("cm").doc("Front reading after the sensor memory"),
        M_RIGHT = real("m_right", |r| group(r, &r.signals.memory, 2)).unit("cm").doc("Right reading after the sensor memory"),
        DELTA_D = real("delta_d", |r| r.signals.bearing.delta_d).unit("cm").doc("Distance to the target at the last step's start"),
        DELTA_THETA = real("delta_theta", |r| r.signals.bearing.delta_theta).unit("rad").doc("Heading error at the last step's start"),
        V_LEFT = real("v_left", |r| r.signals.v_left).unit("cm/s").doc("Left wheel speed applied during the last step"),
        V_RIGHT = real("v_right", |r| r.signals.v_right).unit("cm/s").doc("Right wheel speed applied during the last step"),
        ARRIVED = boolean("arrived", |r| r.stats.arrived_at.is_some()).doc("The centre has been within 5 cm of the target (latches; the robot then stops)"),
        ARRIVAL_TIME = real("arrival_time", arrival_time).unit("s").doc(ARRIVAL_TIME_DOC),
        COLLISIONS = integer("collisions", |r| r.stats.collisions() as i32).doc("Collision events so far (a contact lasting several steps counts once)"),
        // +inf while there is nothing to clear (no obstacles), as in the simulation.
        MIN_CLEARANCE = real("min_clearance", |r| r.stats.min_clearance).unit("cm").doc("Smallest body-to-obstacle distance so far (+inf without obstacles)"),
        PATH_LENGTH = real("path_length", |r| r.stats.path_length).unit("cm").doc("Distance travelled so far"),
    }
}

/// The model's metadata.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "Robot".into(),
        description:
            "The complete wheeled mobile robot with fuzzy navigation (paper figs 1, 15-17)".into(),
        kind: ModelKind::Robot,
        variables: resolve(VARIABLES),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 120.0,
            step_size: fig16().dt,
        },
        resources: vec![(RULES_FILE.into(), NAVIGATION_FCL.as_bytes().to_vec())],
        guid_seed: String::new(),
    }
}

/// The Robot model.
pub struct RobotModel {
    resource_dir: Option<PathBuf>,
    sim: Option<Simulation>,
}

impl RobotModel {
    /// A model reading relative rule files from `ctx`'s resource directory.
    pub fn new(ctx: &Context) -> Self {
        RobotModel {
            resource_dir: ctx.resource_dir.clone(),
            sim: None,
        }
    }

    fn scenario(&self, v: &Values) -> Result<Scenario, ModelError> {
        use vr::*;
        let err = |e: &dyn std::fmt::Display| ModelError::Error(e.to_string());
        let segs = obstacles::parse(v.string(OBSTACLES)).map_err(|e| err(&e))?;
        let (rules, origin) =
            load_rules(v.string(RULES), self.resource_dir.as_deref()).map_err(|e| err(&e))?;
        let config = RobotConfig {
            kinematics: KinematicsParams {
                wheel_base: v.real(WHEEL_BASE),
                radius: v.real(RADIUS),
                max_wheel_speed: v.real(MAX_WHEEL_SPEED),
                ..KinematicsParams::default()
            },
            sensors: SensorSet::paper(v.real(SENSOR_RANGE)),
            memory: memory_params(v, SIDE_HOLD, FRONT_HOLD, RELEASE)?,
            controller: ControllerSpec::Fuzzy { rules, origin },
            reflex: ReflexParams::default(),
        };
        // Start from the bundled single-robot scenario, so that fields the robot
        // crate adds to its scenario types keep their defaults, then set all of ours.
        let mut scenario = fig16();
        scenario.name = "Robot".into();
        scenario.t_max = f64::INFINITY;
        scenario.dt = check_period(v.real(CONTROL_PERIOD)).map_err(|e| err(&e))?;
        scenario.target = [v.real(TARGET_X), v.real(TARGET_Y)];
        scenario.obstacles = segs;
        scenario.robots.truncate(1);
        let spec = scenario
            .robots
            .first_mut()
            .ok_or_else(|| ModelError::Error("fig16.toml has no robot".into()))?;
        spec.name = "robot".into();
        spec.start = Pose::new(v.real(X0), v.real(Y0), v.real(THETA0));
        spec.config = config;
        Ok(scenario)
    }

    fn write(&self, v: &mut Values) {
        if let Some(r) = self.sim.as_ref().and_then(|s| s.robots.first()) {
            write_outputs(VARIABLES, 0, r, v);
        }
    }
}

/// The signals at the start pose with the wheels at rest (pure: no memory update).
pub fn resting_signals(sim: &mut Simulation) {
    let map = &sim.map;
    for r in &mut sim.robots {
        let c = r.robot.config();
        let mut raw = vec![0.0; c.sensors.count()];
        c.sensors.measure(map, &[], &r.state.pose, &mut raw);
        r.signals.memory = raw.clone();
        r.signals.raw = raw;
        r.signals.bearing = position_direction(&r.state.pose, r.target[0], r.target[1]);
        r.signals.v_left = 0.0;
        r.signals.v_right = 0.0;
        r.signals.rates = Default::default();
    }
}

impl Model for RobotModel {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        let scenario = self.scenario(v)?;
        let mut sim =
            Simulation::new(&scenario, false).map_err(|e| ModelError::Error(e.to_string()))?;
        resting_signals(&mut sim);
        self.sim = Some(sim);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, log: &mut Log) -> Result<(), ModelError> {
        let Some(sim) = &mut self.sim else {
            return Err(ModelError::Error("not initialized".into()));
        };
        let before = sim.robots[0].stats.collisions();
        sim.robots[0].target = [v.real(vr::TARGET_X), v.real(vr::TARGET_Y)];
        let step = advance(sim, h);
        let r = &sim.robots[0];
        if r.stats.collisions() > before {
            log.event(format!(
                "collision by t = {:.3} s, ({:.2}, {:.2})",
                sim.t, r.state.pose.x, r.state.pose.y
            ));
        }
        if step.finished_now {
            log.event(format!(
                "arrived at t = {:.3} s (communication point {:.3} s); the robot stops",
                sim.t,
                t + h
            ));
        }
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        match &self.sim {
            Some(sim) => Ok(serde_json::to_value(save_sim(sim))?),
            None => Ok(serde_json::Value::Null),
        }
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), StateError> {
        if state.is_null() {
            self.sim = None;
            return Ok(());
        }
        let snap: SimSnap = serde_json::from_value(state)?;
        let scenario = self
            .scenario(values)
            .map_err(|e| StateError::Rebuild(e.message().to_string()))?;
        let mut sim =
            Simulation::new(&scenario, false).map_err(|e| StateError::Rebuild(e.to_string()))?;
        load_sim(&mut sim, snap)?;
        self.sim = Some(sim);
        Ok(())
    }
}
